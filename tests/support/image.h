// Decoded PNG images for the rendering tests (builds with rendering only: lodepng).
#pragma once

#if FB_HAVE_RENDER

#include <gtest/gtest.h>
#include <lodepng.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "record/renderer.h"

namespace fb::test {

struct Image {
  std::vector<unsigned char> rgb;  // top row first
  unsigned w = 0, h = 0;
  const unsigned char* At(int col, int row) const { return &rgb[3 * (row * w + col)]; }
};

// Decodes PNG bytes as 8-bit RGB; a decoding error fails the test.
inline Image DecodePng(const std::string& png) {
  Image im;
  unsigned char* px = nullptr;
  const unsigned err = lodepng_decode24(
      &px, &im.w, &im.h, reinterpret_cast<const unsigned char*>(png.data()), png.size());
  EXPECT_EQ(err, 0u) << lodepng_error_text(err);
  if (!err) im.rgb.assign(px, px + 3 * im.w * im.h);
  std::free(px);
  return im;
}

inline Image ReadPng(const std::string& path) {
  Image im;
  unsigned char* px = nullptr;
  const unsigned err = lodepng_decode24_file(&px, &im.w, &im.h, path.c_str());
  EXPECT_EQ(err, 0u) << path << ": " << lodepng_error_text(err);
  if (!err) im.rgb.assign(px, px + 3 * im.w * im.h);
  std::free(px);
  return im;
}

// Mean colour of the (2r+1)^2 window around (col, row) of a top-down RGB image of width w.
inline std::vector<double> MeanColour(const std::vector<unsigned char>& rgb, int w, int col,
                                      int row, int r) {
  std::vector<double> c(3, 0.0);
  int n = 0;
  for (int y = row - r; y <= row + r; ++y)
    for (int x = col - r; x <= col + r; ++x, ++n)
      for (int k = 0; k < 3; ++k) c[k] += rgb[3 * (y * w + x) + k];
  for (double& v : c) v /= n;
  return c;
}

// Standard deviation of all channel values: a blank image has almost none.
inline double StdDev(const std::vector<unsigned char>& v) {
  double mean = 0, sq = 0;
  for (unsigned char x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (unsigned char x : v) sq += (x - mean) * (x - mean);
  return std::sqrt(sq / static_cast<double>(v.size()));
}

// Pixel (column, row from the top) in rec's frame of the point inside geom at fraction u of its
// half-size along its x axis, at state d; the test fails when the geom is missing or the point
// is behind the camera.
inline void GeomPixel(const FrameRecorder& rec, const mjModel* m, const mjData* d, const char* geom,
                      double u, double* col, double* row) {
  const int id = mj_name2id(m, mjOBJ_GEOM, geom);
  EXPECT_GE(id, 0) << geom;
  double p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = d->geom_xpos[3 * id + k] + u * m->geom_size[3 * id] * d->geom_xmat[9 * id + 3 * k];
  *col = -1;
  *row = -1;
  EXPECT_TRUE(rec.Project(d, p, col, row)) << geom;
}

}  // namespace fb::test

#endif  // FB_HAVE_RENDER
