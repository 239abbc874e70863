#version 330 core
// Flat shading like the thesis figures: the face normal from screen-space derivatives,
// lit by a headlight (u_shading = 0 draws the colour unlit). Edges are drawn in the same
// pass from the barycentric coordinates, about u_edge_width pixels wide, which costs far
// less on llvmpipe than a line per edge and hides back edges for free. Edges fade where the
// triangle is only a few pixels across (fwidth of the barycentrics is one over its
// heights in pixels), so a dense mesh stays readable instead of turning black.
in vec3 v_view_position;
in vec4 v_color;
in vec3 v_bary;
uniform float u_shading;
uniform float u_edge_alpha; // 0: no edges
uniform float u_edge_width;
out vec4 frag_color;
void main() {
    vec3 n = normalize(cross(dFdx(v_view_position), dFdy(v_view_position)));
    float light = 0.25 + 0.75 * abs(n.z);
    vec3 fill = v_color.rgb * mix(1.0, light, u_shading);
    if (u_edge_alpha > 0.0) { // uniform: the same branch for the whole draw
        vec3 w = fwidth(v_bary);
        vec3 a = smoothstep(w * (u_edge_width * 0.5 - 0.5), w * (u_edge_width * 0.5 + 0.5), v_bary);
        // The largest height: a sliver is long, not dense.
        float pixels = 1.0 / max(min(min(w.x, w.y), w.z), 1e-6);
        float density = clamp((pixels - 2.0) / 6.0, 0.12, 1.0);
        fill = mix(fill, vec3(0.1), (1.0 - min(min(a.x, a.y), a.z)) * u_edge_alpha * density);
    }
    frag_color = vec4(fill, v_color.a);
}
