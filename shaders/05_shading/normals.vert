#version 330 core
// Module 05's normals buffer view (the framework's, not a task): each vertex's object normal through
// the normal matrix of its object, the inverse transpose of the model matrix's upper 3x3.
layout(location = 0) in vec4 a_clip;
layout(location = 2) in vec3 a_normal;
uniform mat4 u_model;
out vec3 v_normal;

void main() {
  gl_Position = a_clip;
  v_normal = transpose(inverse(mat3(u_model))) * a_normal;
}
