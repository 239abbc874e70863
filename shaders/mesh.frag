#version 330 core
// Flat shading like the thesis figures: the face normal from screen-space derivatives,
// lit by a headlight. u_shading = 0 draws the colour unlit (planar views, stack fills).
in vec3 v_view_position;
in vec4 v_color;
uniform float u_shading;
out vec4 frag_color;
void main() {
    vec3 n = normalize(cross(dFdx(v_view_position), dFdy(v_view_position)));
    float light = 0.25 + 0.75 * abs(n.z);
    frag_color = vec4(v_color.rgb * mix(1.0, light, u_shading), v_color.a);
}
