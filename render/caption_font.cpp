#include "caption_font.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#define STB_RECT_PACK_IMPLEMENTATION
#include <stb_rect_pack.h>
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

namespace decimo::render {

namespace {

constexpr int kFirst = 32, kCount = 224; // U+0020 .. U+00FF: ASCII and Latin-1 (degree, micro)
// The sizes the atlas holds; a label takes the nearest and scales its quads to fit.
constexpr float kSizes[] = {11, 13, 16, 20, 26, 34};
constexpr int kAtlas = 1024;

// The next code point of UTF-8 text (Latin-1 only; anything else becomes '?').
int next_code(const std::string& s, size_t& i) {
    const unsigned char c = static_cast<unsigned char>(s[i++]);
    if (c < 0x80) return c;
    if ((c & 0xe0) == 0xc0 && i < s.size()) {
        const int code = ((c & 0x1f) << 6) | (static_cast<unsigned char>(s[i++]) & 0x3f);
        return code < kFirst + kCount ? code : '?';
    }
    while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xc0) == 0x80)
        ++i;
    return '?';
}

CaptionFont pack() {
    CaptionFont f;
    std::FILE* in = std::fopen(caption_font_path(), "rb");
    if (!in) return f;
    std::vector<unsigned char> ttf;
    unsigned char buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, in)) > 0;)
        ttf.insert(ttf.end(), buf, buf + n);
    std::fclose(in);
    f.width = f.height = kAtlas;
    f.alpha.assign(static_cast<size_t>(kAtlas) * kAtlas, 0);
    stbtt_pack_context pc;
    if (!stbtt_PackBegin(&pc, f.alpha.data(), kAtlas, kAtlas, 0, 1, nullptr)) return {};
    stbtt_PackSetOversampling(&pc, 1, 1); // quads land on whole pixels at their own size
    for (float size : kSizes) {
        std::vector<uint8_t> chars(sizeof(stbtt_packedchar) * kCount);
        if (!stbtt_PackFontRange(&pc, ttf.data(), 0, size, kFirst, kCount,
                                 reinterpret_cast<stbtt_packedchar*>(chars.data()))) {
            stbtt_PackEnd(&pc);
            return {};
        }
        f.sizes.push_back(size);
        f.chars.push_back(std::move(chars));
    }
    stbtt_PackEnd(&pc);
    // The packer leaves a one-texel border; its corner becomes the solid texel for boxes.
    f.alpha[0] = 255;
    f.solid_u = f.solid_v = 0.5f / kAtlas;
    f.loaded = true;
    return f;
}

} // namespace

const char* caption_font_path() {
    return DECIMO_FONT_PATH;
}

const CaptionFont& caption_font() {
    static const CaptionFont font = pack();
    return font;
}

size_t CaptionFont::nearest_size(float pixels) const {
    size_t k = 0;
    for (size_t i = 1; i < sizes.size(); ++i)
        if (std::abs(sizes[i] - pixels) < std::abs(sizes[k] - pixels)) k = i;
    return k;
}

void CaptionFont::layout(const std::string& text, float x, float y, float pixels,
                         std::vector<GlyphQuad>& out) const {
    if (!loaded) return;
    const size_t k = nearest_size(pixels);
    const float scale = pixels / sizes[k];
    const auto* chars = reinterpret_cast<const stbtt_packedchar*>(this->chars[k].data());
    // stbtt places glyphs on a baseline; the top of the text is about 0.8 of its size above.
    float pen_x = 0;
    const float baseline = sizes[k] * 0.8f;
    for (size_t i = 0; i < text.size();) {
        const int code = next_code(text, i);
        if (code < kFirst) continue;
        float px = pen_x, py = baseline;
        stbtt_aligned_quad q;
        stbtt_GetPackedQuad(chars, width, height, code - kFirst, &px, &py, &q, 1);
        out.push_back({x + q.x0 * scale, y + q.y0 * scale, x + q.x1 * scale, y + q.y1 * scale, q.s0,
                       q.t0, q.s1, q.t1});
        pen_x = px;
    }
}

float CaptionFont::text_width(const std::string& text, float pixels) const {
    if (!loaded) return 0;
    const size_t k = nearest_size(pixels);
    const auto* chars = reinterpret_cast<const stbtt_packedchar*>(this->chars[k].data());
    float pen = 0;
    for (size_t i = 0; i < text.size();) {
        const int code = next_code(text, i);
        if (code >= kFirst) pen += chars[code - kFirst].xadvance;
    }
    return pen * pixels / sizes[k];
}

} // namespace decimo::render
