#version 330 core
// Module 07 — the framework's depth pass (not a student file): depth only, no colour attachment.

void main() {
}
