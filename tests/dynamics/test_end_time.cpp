// dynamics/end_time.hpp: a run of N steps of end_time / N ends after N steps, on end_time, with
// no sliver step from the rounding of the accumulated time; a step that would pass end_time is
// shortened to end on it.
#include "dynamics/end_time.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace redyn::dynamics;

TEST_CASE("time-accurate runs end on end_time without a sliver step", "[unit]") {
  // The default case's step (a period of k = 0.05 at Mach 0.8 over 96) and others.
  for (const double end_time : {32.724923474893676, 628.31853071795864, 1.0, 0.2, 3.0e4}) {
    for (const int n : {7, 40, 96, 768, 100000}) {
      const double dt = end_time / n;
      double t = 0.0;
      int steps = 0;
      double last = dt;
      while (!end_time_reached(t, end_time) && steps < 2 * n) {
        last = step_to_end_time(t, dt, end_time);
        t += last;
        ++steps;
      }
      INFO("end " << end_time << ", " << n << " steps: ran " << steps << ", last step " << last
                  << ", t - end " << t - end_time);
      CHECK(steps == n);
      // The last step absorbs the rounding: within the tolerance of end_time.
      CHECK(std::abs(last - dt) <= end_time_tolerance * end_time);
      CHECK(std::abs(t - end_time) <= 1e-12 * end_time);
    }
  }
  // A step that would pass the end is shortened; one well short of it is kept.
  CHECK(step_to_end_time(0.9, 0.25, 1.0) == Approx(0.1).epsilon(1e-12));
  CHECK(step_to_end_time(0.5, 0.25, 1.0) == 0.25);
  CHECK_FALSE(end_time_reached(0.999, 1.0));
  CHECK_FALSE(end_time_reached(1.0e9, 0.0));  // no end time
}
