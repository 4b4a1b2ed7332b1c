// SPDX-License-Identifier: GPL-3.0-or-later
// FrameClock: frames at fixed simulated-time intervals, whatever the step size or the speed
// of the run. Frame k is due at the first state at or after t = k / fps (within half a step).
// Shared by the command line's --frames/--movie and the desktop application's recording.
#pragma once

namespace gaitsym::render {

struct FrameClock {
    double fps = 30;
    long long next = 0; // the index of the next frame to write

    bool due(double time, double stepSize) const
    {
        return time >= double(next) / fps - 0.5 * stepSize;
    }
};

} // namespace gaitsym::render
