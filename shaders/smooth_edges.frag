#version 330 core
// Post-process anti-aliasing in the spirit of FXAA: where the luma of the four diagonal
// neighbours spans a visible range, blend along the direction of the edge they imply.
// On llvmpipe this costs ~12 ms at 1280x800 where 4x multisampling costs tens (so the
// window skips it while the camera moves), and the lines and edges drawn by the other
// shaders are already smooth.
in vec2 v_uv;
uniform sampler2D u_image;
uniform vec2 u_texel; // 1 / image size
out vec4 frag_color;

float luma(vec3 c) {
    return dot(c, vec3(0.299, 0.587, 0.114));
}

// The five taps every pixel takes read texels directly: on llvmpipe a filtered fetch
// costs several times an unfiltered one, and these sit on texel centres anyway.
vec3 texel(ivec2 p) {
    return texelFetch(u_image, clamp(p, ivec2(0), textureSize(u_image, 0) - 1), 0).rgb;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 centre = texelFetch(u_image, p, 0).rgb;
    float m = luma(centre);
    float nw = luma(texel(p + ivec2(-1, 1)));
    float ne = luma(texel(p + ivec2(1, 1)));
    float sw = luma(texel(p + ivec2(-1, -1)));
    float se = luma(texel(p + ivec2(1, -1)));
    float lo = min(m, min(min(nw, ne), min(sw, se)));
    float hi = max(m, max(max(nw, ne), max(sw, se)));
    if (hi - lo < max(1.0 / 32.0, hi / 8.0)) { // flat: leave it alone
        frag_color = vec4(centre, 1.0);
        return;
    }
    // The gradient across the edge, turned 90 degrees, is the direction along it.
    vec2 dir = vec2((sw + se) - (nw + ne), (nw + sw) - (ne + se));
    float bias = max((nw + ne + sw + se) / 32.0, 1.0 / 128.0);
    dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + bias), -8.0, 8.0) * u_texel;
    vec3 near = 0.5 * (texture(u_image, v_uv - dir / 6.0).rgb + texture(u_image, v_uv + dir / 6.0).rgb);
    vec3 far = 0.5 * near + 0.25 * (texture(u_image, v_uv - dir / 2.0).rgb +
                                    texture(u_image, v_uv + dir / 2.0).rgb);
    float lf = luma(far);
    // The wide blend may reach across another edge; then keep the narrow one.
    frag_color = vec4((lf < lo || lf > hi) ? near : far, 1.0);
}
