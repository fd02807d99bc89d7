#version 330 core
// Depth only: the fragment's depth is all the shadow map keeps.
void main() {}
