#pragma once
// Three doubles by value, for the loops over elements or triangles that GCC vectorises (one
// element per lane): unlike Eigen's fixed vectors or a local array, a struct of scalars stays in
// registers through vectorisation. Only what those loops use.
namespace ghostflow::sim::lanes {

struct D3 {
  double x, y, z;
};
inline D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline D3 operator*(double s, D3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
// The triple at p[i], p[i + 1], p[i + 2] (i: a coordinate offset, 3 x a node index).
inline D3 load3(const double* p, int i) { return {p[i], p[i + 1], p[i + 2]}; }

}  // namespace ghostflow::sim::lanes
