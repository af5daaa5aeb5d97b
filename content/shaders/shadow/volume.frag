#version 450 core
// Stencil-only: the z-fail counts happen in the stencil operations.
void main() {}
