// 5x7 bitmap font for picture labels (our own glyphs, see font5x7.cpp).
// Each glyph is 7 rows top to bottom, bit 4 the leftmost column; a glyph
// cell is 6x8 with its spacing. Characters without a glyph draw as a box.
#pragma once

namespace drum::io {

constexpr int kGlyphW = 5, kGlyphH = 7, kGlyphAdvance = 6;

const unsigned char* glyph5x7(char ch);

}  // namespace drum::io
