// Unit tests of the periodic reference rule (src/WOODBEAM/beam_reference_image.h):
// a beam whose unwrapped vector is longer than half a periodic box length cannot be
// taken by the minimum image; shorter beams, non-periodic dimensions and beams of
// half the box up to round-off can.

#include "beam_reference_image.h"

#include <gtest/gtest.h>

using namespace WoodBeam;

namespace {
const double BOX[2] = {100.0, 80.0};
const int PP[2] = {1, 1};

int conflict(double dx, double dy, const int *periodic = PP, const double *prd = BOX)
{
  const double du[2] = {dx, dy};
  return reference_image_conflict(du, prd, periodic);
}
}    // namespace

TEST(ReferenceImage, LongBeamInPeriodicDimension)
{
  EXPECT_EQ(conflict(70.0, 0.0), 0);     // x = 10 -> 80 in a 100 box: would become 30
  EXPECT_EQ(conflict(-70.0, 0.0), 0);
  EXPECT_EQ(conflict(0.0, 41.0), 1);     // y: more than half of 80
  EXPECT_EQ(conflict(0.0, -79.0), 1);
  EXPECT_EQ(conflict(150.0, 0.0), 0);    // more than a box length
}

TEST(ReferenceImage, FirstDimensionIsReported)
{
  EXPECT_EQ(conflict(70.0, 60.0), 0);
  EXPECT_EQ(conflict(30.0, 60.0), 1);
}

TEST(ReferenceImage, ShortBeamsAgree)
{
  EXPECT_EQ(conflict(30.0, 0.0), -1);    // the 80 -> 10 beam with image flag +1 on 10
  EXPECT_EQ(conflict(-30.0, 39.9), -1);
  EXPECT_EQ(conflict(0.0, 0.0), -1);
  EXPECT_EQ(conflict(49.999, -39.999), -1);
}

TEST(ReferenceImage, HalfTheBoxUpToRoundOff)
{
  EXPECT_EQ(conflict(50.0, 0.0), -1);
  EXPECT_EQ(conflict(50.0 * (1.0 + 1e-12), -40.0 * (1.0 + 1e-12)), -1);
  EXPECT_EQ(conflict(50.0 * (1.0 + 1e-6), 0.0), 0);
  EXPECT_EQ(conflict(0.0, -40.0 * (1.0 + 1e-6)), 1);
}

TEST(ReferenceImage, NonPeriodicDimensionsAreNotChecked)
{
  const int px[2] = {1, 0}, py[2] = {0, 1}, none[2] = {0, 0};
  EXPECT_EQ(conflict(0.0, 70.0, px), -1);
  EXPECT_EQ(conflict(70.0, 0.0, py), -1);
  EXPECT_EQ(conflict(70.0, 70.0, none), -1);
  EXPECT_EQ(conflict(70.0, 70.0, py), 1);
}

TEST(ReferenceImage, BoxFractionsOfATriclinicBox)
{
  const double unit[2] = {1.0, 1.0};
  EXPECT_EQ(conflict(0.6, 0.1, PP, unit), 0);
  EXPECT_EQ(conflict(0.4, -0.45, PP, unit), -1);
}
