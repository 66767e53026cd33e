#pragma once

#include <cstddef>
#include <string_view>

// Titles that fit their page: PLplot has no text metrics in its public API (plstrl is in the
// private header), so a line's width is estimated from its visible characters and the
// character height, and the text is drawn smaller when the estimate is wider than the page.
// Pure: text and sizes in, a scale out.

namespace hopsweep::plot {

// The glyphs `text` shows: UTF-8 code points, with PLplot's escapes #u and #d (raise, lower)
// counting nothing, #g followed by a letter (a Greek letter) one, ## one.
std::size_t VisibleChars(std::string_view text);

// An average glyph of the cairo drivers' sans font is at most this many character heights wide
// (measured on the 1000 px pages: a title of 44 glyphs at 6.8 mm is 4.4 mm a glyph, 0.65; a
// subtitle 0.70 with its digits and capitals): the estimate errs wide, so a fitted line fits.
inline constexpr double kGlyphWidthPerHeight = 0.72;

// The character scale at which `text` fits `width_mm`: `scale` itself when its estimated width
// at char_height_mm (the height at `scale`) fits, else scale reduced in proportion, but not
// below min_fraction * scale (a line that long is clipped rather than unreadable).
double FittedScale(std::string_view text, double scale, double char_height_mm, double width_mm,
                   double min_fraction = 0.55);

}  // namespace hopsweep::plot
