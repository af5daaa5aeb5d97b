#version 450 core
// Depth pre-pass: depth only; the colour attachment is masked off.
void main() {}
