// FrameOptions: what the command line asked to draw (frames, snapshots, a movie) and how the
// camera is placed. Read by CommandLine, used by FrameOutput.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gaitsym {

struct FrameOptions {
    std::string framesFolder;                                        // --frames
    double fps = 30;                                                 // --fps
    int width = 1280, height = 720;                                  // --size, -W
    std::vector<std::pair<double, std::string>> snapshots;           // --snapshot TIME FILE
    std::string movieFile;                                           // --movie
    std::optional<double> fieldOfView, distance, azimuth, elevation; // -f, -D, ...
    std::optional<Eigen::Vector3d> target;                           // --target
    std::optional<std::string> tracking;                             // --track none|x|full
    double trackingOffset = 0;                                       // --track-offset
    bool wireframe = false;                                          // --wireframe
    bool wanted() const
    {
        return !framesFolder.empty() || !snapshots.empty() || !movieFile.empty();
    }
};

} // namespace gaitsym
