#pragma once
// The one place that includes OpenGL. Linux/glvnd exports every core entry point from libGL, so
// prototypes are enough and no loader is needed (docs/humanoid.md §4.2). Only GL 3.3 core features
// are used, although Mesa's llvmpipe hands out a 4.5 core context.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
