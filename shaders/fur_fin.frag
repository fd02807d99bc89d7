#version 330 core
// Fins share the shells' shading: fur.frag, with the hair read from the
// fins' side view (fur/fin_texture.h) instead of the layout.
#define FUR_FIN 1
#include "fur.frag"
