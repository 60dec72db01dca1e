// Unit tests of the frame rule of fix beam/frames (src/WOODBEAM/beam_frames.h):
//
//  * at a steady progress of 0.3 per decision the frames are the decisions at which
//    floor(p) changes (every 3rd or 4th), counted against a direct count of the crossings;
//  * the budget holds whatever the progress (also 100 integers per decision), the final
//    frame kept free (at most budget - 1 in the run);
//  * the spacing doubles once 3/4 of the budget is used, and p stays continuous;
//  * no progress, no frame.

#include "beam_frames.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace WoodBeam;

TEST(BeamFrames, FramesAreTheIntegerCrossings)
{
  FrameBudget s;
  s.budget = 1000;    // large: no doubling below 750 frames
  frames_start(s, 0.0);
  int frames = 0, crossings = 0;
  for (int k = 1; k <= 200; k++) {
    const double q = 0.3 * k;
    frames += frames_decide(s, q);
    crossings += std::floor(0.3 * k) != std::floor(0.3 * (k - 1));
  }
  EXPECT_EQ(frames, crossings);
  EXPECT_EQ(frames, 60);    // floor(0.3 * 200)
  EXPECT_EQ(s.used, frames + 1);
  EXPECT_EQ(s.m, 1.0);
}

TEST(BeamFrames, BudgetHoldsAndFinalFrameStaysFree)
{
  for (double rate : {0.5, 2.0, 100.0}) {
    FrameBudget s;
    s.budget = 20;
    frames_start(s, 0.0);
    int frames = 1;
    for (int k = 1; k <= 10000; k++) frames += frames_decide(s, rate * k);
    EXPECT_LE(frames, 19) << rate;
    EXPECT_EQ(frames, s.used) << rate;
  }
}

TEST(BeamFrames, SpacingDoublesAtThreeQuartersAndPStaysContinuous)
{
  FrameBudget s;
  s.budget = 40;
  frames_start(s, 0.0);
  double q = 0.0;
  while (s.used < 30.0) {    // 3/4 of 40: the doubling
    q += 1.0;
    frames_decide(s, q);
  }
  EXPECT_EQ(s.m, 2.0);
  const double p = s.p_last;
  q += 1.0;
  frames_decide(s, q);
  EXPECT_NEAR(s.p_last - p, 0.5, 1e-12);    // one unit of q is half a unit of p now
}

TEST(BeamFrames, NoProgressNoFrame)
{
  FrameBudget s;
  s.budget = 10;
  frames_start(s, 5.0);
  for (int k = 0; k < 100; k++) EXPECT_FALSE(frames_decide(s, 5.0));
  EXPECT_EQ(s.used, 1.0);
}
