// The tuning of the recovery behaviours (recovery_behavior.h), in one place.
#pragma once

namespace rrt_replanner {

struct EscapeParams {
  double radius{2.5};  // m: poses sampled within it
  int candidates{40};  // poses sampled per cycle
};

struct UnstickParams {
  double distance{0.3};  // m
  double speed{0.2};     // m/s
};

struct BackOffParams {
  double distance{1.5};  // m: the longest
  int steps{3};          // distances tried up to it; 0: never
  double speed{1.0};     // m/s
};

struct RecoveryParams {
  // A robot is safe where it can stand `wait` seconds before anything reaches it: the recoveries
  // that get it out of something's way start when where it stands is not, and end where it is.
  double wait{3.0};  // s
  EscapeParams escape;
  UnstickParams unstick;
  BackOffParams back_off;
};

}  // namespace rrt_replanner
