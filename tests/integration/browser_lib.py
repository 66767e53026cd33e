"""Debian's headless Chromium driven by Selenium, as the dashboard's browser tests use it:
one driver with a private profile under the screenshots' folder, a bounded wait, a failure
that closes the browser, and full-page screenshots kept as the test's artefacts."""
import os
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service


class Browser:
    def __init__(self, out, width=1400, height=1000):
        self.out, self.width, self.height = out, width, height
        opts = webdriver.ChromeOptions()
        opts.binary_location = "/usr/bin/chromium"
        for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                     "--disable-background-networking", "--disable-component-update", "--disable-sync",
                     "--window-size=%d,%d" % (width, height),
                     "--user-data-dir=" + os.path.join(out, ".chrome-profile")]:
            opts.add_argument(flag)
        self.driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
        self.driver.set_page_load_timeout(30)
        self.driver.set_script_timeout(30)

    def fail(self, why):
        print("FAIL: " + why, file=sys.stderr)
        self.driver.quit()
        sys.exit(1)

    def wait(self, what, predicate, limit):
        deadline = time.time() + limit
        while time.time() < deadline:
            value = predicate()
            if value:
                return value
            time.sleep(0.2)
        self.fail("timed out after %d s waiting for %s" % (limit, what))

    def shot(self, file):
        """The whole page, every image in it loaded (lazy ones are asked for now, bounded)."""
        d = self.driver
        height = d.execute_script("return document.documentElement.scrollHeight")
        d.set_window_size(self.width, min(max(height, 800), 12000))
        d.execute_async_script("""
            const done = arguments[arguments.length - 1];
            const imgs = Array.from(document.images);
            imgs.forEach(i => { i.loading = 'eager'; });
            Promise.all(imgs.map(i => i.decode().catch(() => null))).then(() => done());""")
        d.save_screenshot(os.path.join(self.out, file))
        d.set_window_size(self.width, self.height)
