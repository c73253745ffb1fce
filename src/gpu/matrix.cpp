// Mat4: the few matrix operations the cameras need (column-major, OpenGL convention).
#include <cmath>

#include "aclight/gl_camera.hpp"

namespace aclight {

Mat4 Mat4::identity() {
  Mat4 r;
  r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0f;
  return r;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int c = 0; c < 4; ++c) {
    for (int row = 0; row < 4; ++row) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += static_cast<double>(a.m[4 * k + row]) * b.m[4 * c + k];
      r.m[4 * c + row] = static_cast<float>(s);
    }
  }
  return r;
}

Mat4 inverse(const Mat4& a) {
  // Gauss-Jordan elimination with partial pivoting, in double.
  double w[4][8];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      w[r][c] = a.m[4 * c + r];
      w[r][4 + c] = r == c ? 1.0 : 0.0;
    }
  }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r) {
      if (std::fabs(w[r][c]) > std::fabs(w[pivot][c])) pivot = r;
    }
    for (int k = 0; k < 8; ++k) std::swap(w[c][k], w[pivot][k]);
    const double d = w[c][c];
    if (d == 0.0) return Mat4::identity();  // singular: not produced by our cameras
    for (int k = 0; k < 8; ++k) w[c][k] /= d;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = w[r][c];
      for (int k = 0; k < 8; ++k) w[r][k] -= f * w[c][k];
    }
  }
  Mat4 r;
  for (int row = 0; row < 4; ++row) {
    for (int c = 0; c < 4; ++c) r.m[4 * c + row] = static_cast<float>(w[row][4 + c]);
  }
  return r;
}

}  // namespace aclight
