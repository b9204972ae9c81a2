#version 330 core
// One colour, opaque: overlapping class sets keep their own colours (no blend the legend lacks).
uniform vec3 u_color;
out vec4 frag_color;
void main() { frag_color = vec4(u_color, 1.0); }
