#include "TimeLoop.h"

#include "Error.h"
#include "TimeName.h"

#include <cmath>

namespace tabletsim {

TimeLoop::TimeLoop(double startTime, long long startStep, double dt, const StageControl& stage, const Control& control,
                   double cellsPerStep)
    : startTime_(startTime), dt_(dt), endTime_(stage.endTime), writeInterval_(stage.writeInterval),
      maxClockTime_(control.maxClockTime), startStep_(startStep), step_(startStep), time_(startTime),
      start_(Clock::now()), progress_(stage.endTime, cellsPerStep, control.progressInterval) {
    if (!(dt > 0)) throw Error("time step must be positive");
    // The first write time after the start, on the grid of writeInterval from t = 0.
    nextWrite_ = (std::floor(startTime / writeInterval_ + 0.5 * dt / writeInterval_) + 1.0) * writeInterval_;
}

bool TimeLoop::run() {
    if (last_ || time_ >= endTime_ - 0.5 * dt_) return false;
    ++step_;
    time_ = startTime_ + double(step_ - startStep_) * dt_; // no drift from summing dt
    write_ = false;
    endStop_ = time_ >= endTime_ - 0.5 * dt_;
    if (time_ >= nextWrite_ - 0.5 * dt_) {
        write_ = true;
        while (nextWrite_ <= time_ + 0.5 * dt_) nextWrite_ += writeInterval_;
    }
    if (maxClockTime_ > 0 && std::chrono::duration<double>(Clock::now() - start_).count() >= maxClockTime_) {
        clockStop_ = true;
        Log::info("maxClockTime = " + timeName(maxClockTime_) + " s of wall time reached: writing time " +
                  timeName(time_) + " and stopping (a continued run starts there)");
    }
    last_ = endStop_ || clockStop_;
    write_ = write_ || last_;
    progress_.update(time_, step_);
    return true;
}

} // namespace tabletsim
