#include "client/serve/serve.h"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <random>
#include <thread>
#include <chrono>

#include "client/serve/background_loop.h"
#include "client/serve/db_progress.h"
#include "client/serve/http_server.h"
#include "client/serve/live_progress.h"
#include "client/serve/sweep_views.h"
#include "core/model/user_error.h"

namespace hopsweep::serve {
namespace {

namespace fs = std::filesystem;

std::string NewToken() {
  std::random_device random;  // /dev/urandom
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 32; ++i) token += kHex[random() & 15];
  return token;
}

std::string ReadToken(const std::string& path) {
  std::ifstream in(path);
  std::string token;
  if (!in || !std::getline(in, token)) throw UserError("cannot read a token from --token-file " + path);
  while (!token.empty() && std::isspace(static_cast<unsigned char>(token.back()))) token.pop_back();
  if (token.size() < 16) {
    throw UserError("--token-file " + path + ": the token has " + std::to_string(token.size()) +
                               " characters; at least 16 are needed");
  }
  return token;
}

// Set by the SIGINT/SIGTERM handler (an atomic store is async-signal-safe), read by the thread
// that stops the server. A sigwait thread would not do: libraries start threads before
// Serve could block the signals in them.
std::atomic<int> stop_signal{0};
extern "C" void OnStopSignal(int signal) { stop_signal.store(signal); }

bool WantsLive(const ServeOptions& c) {
  if (c.no_live) return false;
  return c.domain >= 0 || !c.dds_profile.empty() || !c.identity.empty() || std::getenv("HOPSWEEP_DOMAIN") != nullptr;
}

// The options checked, in this order; the address to listen on.
ListenAddress CheckedListen(const ServeOptions& c) {
  Validate(c.limits);
  const ListenAddress address = ParseListen(c.listen);
  if (!c.token_file.empty() && !c.allow_control) throw UserError("--token-file needs --allow-control");
  if (!fs::is_regular_file(c.db)) throw UserError("no results database at --db " + c.db);
  return address;
}

void CatchStopSignals() {
  struct sigaction on_stop {};
  on_stop.sa_handler = OnStopSignal;
  sigemptyset(&on_stop.sa_mask);
  sigaction(SIGINT, &on_stop, nullptr);
  sigaction(SIGTERM, &on_stop, nullptr);
}

// A sweep's tables and plots, from its stored points (the fit surface only once it has ended).
ViewsCache::Builder ViewsBuilder(const std::string& db) {
  return [db](store::ResultsStore& store, const std::string& id, bool ended) {
    ViewInputs in;
    in.db_path = db;
    in.sweep_id = id;
    in.fit_surface = ended;
    return BuildSweepViews(store, in);
  };
}

void PrintListening(const ServeOptions& c, const ListenAddress& address, int port, const LiveLink* live,
                    const std::string& token, std::ostream& out) {
  const std::string host = address.host.find(':') != std::string::npos ? "[" + address.host + "]" : address.host;
  out << "hopsweep serve: http://" << host << ":" << port << "/ on " << c.db << " ("
      << (c.allow_control ? "control enabled" : "read-only") << "; "
      << (live ? "live progress on DDS domain " + std::to_string(live->domain_id()) : std::string("progress from the database"))
      << ")\n";
  if (c.allow_control && c.token_file.empty()) out << "control token: " << token << "\n";
  out.flush();
}

// Serves until a stop signal (or the server's own end); open event streams end at once.
void ServeUntilStopped(HttpServer& server, LiveBoard& board) {
  bool stopped = false;  // the watcher's alone until watcher.Stop() has returned
  auto stop = [&] {
    if (stopped) return;
    stopped = true;
    board.Shutdown();
    server.Stop();
  };
  // A signal is looked for every 50 ms: the handler may only set the flag.
  BackgroundLoop watcher(std::chrono::milliseconds(50), [&] {
    if (stop_signal.load() != 0) stop();
    return false;
  });
  server.Run();
  watcher.Stop();
  stop();
}

}  // namespace

int Serve(const ServeOptions& c, std::ostream& out) {
  const ListenAddress address = CheckedListen(c);
  CatchStopSignals();

  StorePool pool(c.db, static_cast<std::size_t>(c.limits.threads) + 2);
  LiveBoard board;
  std::unique_ptr<LiveLink> live;
  if (WantsLive(c)) live = std::make_unique<LiveLink>(LiveConfig{c.dds_profile, c.domain, c.timeout_s, c.identity}, board);
  DatabaseProgress db_progress(pool, board);
  ViewsCache views(pool, board, ViewsBuilder(c.db), c.limits);
  ServeContext context{pool, views, board, live.get(), c.limits, {c.allow_control, ""}, address.host};
  if (c.allow_control) context.control.token = c.token_file.empty() ? NewToken() : ReadToken(c.token_file);

  const LibraryAssets libraries = LibraryAssets::Load(LibraryAssets::DefaultDir());
  context.libraries = &libraries;
  for (const std::string& m : libraries.missing()) {
    out << "hopsweep serve: interactive plots off (static figures only): cannot read " << m << "\n";
  }
  HttpServer server(context, c.limits);
  PrintListening(c, address, server.Bind(address), live.get(), context.control.token, out);
  ServeUntilStopped(server, board);
  // A views computation cannot be interrupted (~40 s at 10^6 points) and reads a database it
  // never writes: a stop does not wait for it. Everything else is closed by now but the
  // read-only connections and the DDS participant, which the process's end closes.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (views.busy() && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (views.busy()) {
    out << "hopsweep serve: stopped (a views computation was abandoned)\n";
    out.flush();
    std::_Exit(0);
  }
  out << "hopsweep serve: stopped\n";
  return 0;
}

}  // namespace hopsweep::serve
