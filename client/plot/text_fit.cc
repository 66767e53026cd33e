#include "client/plot/text_fit.h"

#include <algorithm>

namespace hopsweep::plot {

std::size_t VisibleChars(std::string_view text) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '#' && i + 1 < text.size()) {
      const char next = text[i + 1];
      if (next == 'u' || next == 'd') { ++i; continue; }
      if (next == 'g' && i + 2 < text.size()) { i += 2; ++n; continue; }
      if (next == '#') { ++i; ++n; continue; }
    }
    if ((c & 0xC0) != 0x80) ++n;  // not a UTF-8 continuation byte
  }
  return n;
}

double FittedScale(std::string_view text, double scale, double char_height_mm, double width_mm,
                   double min_fraction) {
  const double estimated = static_cast<double>(VisibleChars(text)) * kGlyphWidthPerHeight * char_height_mm;
  if (estimated <= width_mm || estimated <= 0) return scale;
  return std::max(scale * width_mm / estimated, scale * min_fraction);
}

}  // namespace hopsweep::plot
