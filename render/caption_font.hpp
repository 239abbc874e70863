// The font of snapshot captions, legends and plot labels: Debian's DejaVu Sans (the
// viewer's ImGui panels load the same file), packed by stb_truetype into one alpha atlas at
// a few pixel sizes. Text is laid out as textured quads in pixels; the renderer draws them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace decimo::render {

// The TrueType file (fonts-dejavu-core), found when the project was configured.
const char* caption_font_path();

struct GlyphQuad {
    float x0, y0, x1, y1; // pixels, y down
    float u0, v0, u1, v1; // atlas coordinates
};

struct CaptionFont {
    int width = 0, height = 0;
    std::vector<uint8_t> alpha; // width * height coverage; texel (0, 0) is solid
    // Where a quad with the solid texel samples, for untextured boxes drawn with text.
    float solid_u = 0, solid_v = 0;
    bool loaded = false; // false: the file could not be read (empty atlas)

    // Quads for UTF-8 text (Latin-1 glyphs) whose top left is at (x, y), `pixels` high.
    void layout(const std::string& text, float x, float y, float pixels,
                std::vector<GlyphQuad>& out) const;
    float text_width(const std::string& text, float pixels) const;

    std::vector<float> sizes;                // the pixel sizes packed
    std::vector<std::vector<uint8_t>> chars; // per size, stb_truetype's stbtt_packedchar records
    size_t nearest_size(float pixels) const;
};

// Packed once, on first use.
const CaptionFont& caption_font();

} // namespace decimo::render
