// The live loop's deadline: the frame budget is the source's frame period, and the GA's generations per frame
// are the lever. A frame that runs over takes the generations down at once, in proportion to the over-run;
// a run of frames well inside the budget brings them back up one at a time, so the loop settles just inside
// its deadline instead of oscillating around it.
#pragma once

namespace dualeye::servo {

class GenerationGovernor {
 public:
  // most: the config's generations per frame; least: the floor (servo.min_generations, clamped to most);
  // period_s: the frame budget (> 0).
  GenerationGovernor(int most, int least, double period_s);

  // After a frame whose processing (pair in hand to command sent) took frame_s: the generations for the next.
  int after_frame(double frame_s);
  int generations() const { return generations_; }
  long overruns() const { return overruns_; }

  static constexpr double kHeadroom = 0.8;  // aim at this share of the budget after an over-run
  static constexpr double kCalm = 0.6;      // a frame under this share of the budget counts as calm ...
  static constexpr int kCalmFrames = 15;    // ... and this many calm frames in a row add one generation

 private:
  int most_, least_;
  double period_s_;
  int generations_;
  int calm_ = 0;
  long overruns_ = 0;
};

}  // namespace dualeye::servo
