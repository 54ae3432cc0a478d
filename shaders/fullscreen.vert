#version 320 es
// Shared vertex stage of every post-processing pass.
precision highp float;
#include "common/fullscreen.vert.glsl"
