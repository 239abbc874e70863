#version 330 core
// Captions and legend boxes: the colour, with the font atlas's coverage as alpha (boxes
// sample its solid texel).
in vec4 v_color;
in vec2 v_uv;
uniform sampler2D u_font;
out vec4 frag_color;
void main() { frag_color = vec4(v_color.rgb, v_color.a * texture(u_font, v_uv).r); }
