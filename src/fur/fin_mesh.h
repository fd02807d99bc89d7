// Fins (Lengyel et al. 2001): a quad standing on each edge of the shells'
// cube-sphere grid, from the core (height 0) out to the longest tip (1).
// Shells seen edge-on at a silhouette show their layers as separate rings;
// a fin there shows the hair from the side. The renderer draws only the fins
// near a silhouette (shaders/fur_fin.vert), but every tribble uses the same
// mesh, so all of them go in one instanced draw.
//
// Each face emits its edges in two directions (along s, then along t), on
// grid lines 0..n, so the edges on a face border appear once per face: each
// copy shows only the hair on its own face (fur/fin_texture.h), and the two
// add up to the hair on both sides.
#pragma once
#include "scene/mesh_data.h"

namespace tribbles {

// The fin texture layer of one grid line: face 0..5, direction 0 (edges
// along s, at t = line / n) or 1 (along t, at s = line / n), line 0..n.
int fin_strip(int face, int direction, int line, int subdivisions);
int fin_strip_count(int subdivisions);

// Fin vertices, in MeshData's Vertex (every face emits the same count, so a
// vertex's face is its index / fin_face_vertices):
//   position  the edge end on the unit sphere (its surface normal)
//   normal    the fin's normal: perpendicular to the edge and the surface
//   tangent   xyz the surface normal at the edge's middle (the four corners
//             of a fin decide alike whether it is drawn), w its strip layer
//   uv        x the edge end's place along its grid line (0..1 of the face),
//             y its height, 0 at the core and 1 at the tips
MeshData make_fin_mesh(int subdivisions);
int fin_face_vertices(int subdivisions);

} // namespace tribbles
