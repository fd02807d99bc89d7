// Per-frame values shared by every program (render/frame_uniforms.cpp, std140).
layout(std140) uniform Frame {
    mat4 u_view;
    mat4 u_projection;
    mat4 u_view_projection;
    vec4 u_eye;             // xyz: camera position, world space
    vec4 u_light_direction; // xyz: unit vector from surfaces toward the light
    vec4 u_light_color;     // rgb: light radiance (linear)
    vec4 u_ambient;         // rgb: sky fill (linear)
    vec4 u_time_beat;       // x: demo time in seconds (wraps hourly), y: beat 0..1
};

// Distance along the view axis of a window depth (perspective projection).
float view_distance(float depth) { return u_projection[3][2] / (2.0 * depth - 1.0 + u_projection[2][2]); }
