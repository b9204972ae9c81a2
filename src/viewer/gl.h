// OpenGL for the viewer: 3.3 core prototypes from <GL/glcorearb.h>, resolved at link time against
// libGL (glvnd + Mesa export every core entry point), so no function loader is needed. ImGui's
// OpenGL3 backend keeps its own loader for its own calls. Include this before GLFW (which is told not
// to include any GL header itself).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE
