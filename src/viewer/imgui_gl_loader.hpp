// Force-included into the Dear ImGui OpenGL3 backend (imgui_impl_opengl3.cpp, compiled with
// IMGUI_IMPL_OPENGL_LOADER_CUSTOM): makes the core GL 3.3 prototypes visible so the backend calls
// libGL directly, like the project's renderer, instead of its own dlopen-based loader. No paper
// equation.
#pragma once
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
