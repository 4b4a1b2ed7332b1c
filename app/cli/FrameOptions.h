// SPDX-License-Identifier: GPL-3.0-or-later
// FrameOptions: what the command line asked to draw (frames, snapshots, a movie) and how the
// camera is placed. Read by CommandLine, used by FrameOutput.
#pragma once

#include <Eigen/Core>

#include <array>
#include <charconv>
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
    std::optional<std::array<int, 3>> bodyColour;                    // --body-colour RRGGBB
    bool shadows = true;                                             // --no-shadows
    bool wanted() const
    {
        return !framesFolder.empty() || !snapshots.empty() || !movieFile.empty();
    }
};

// Six hexadecimal digits RRGGBB (a leading # allowed) as red, green and blue 0 to 255.
inline std::optional<std::array<int, 3>> parseHexColour(const std::string &text)
{
    const std::string digits = !text.empty() && text[0] == '#' ? text.substr(1) : text;
    if (digits.size() != 6)
        return std::nullopt;
    std::array<int, 3> rgb{};
    for (int i = 0; i < 3; ++i) {
        const char *first = digits.data() + 2 * i;
        const auto [end, error] = std::from_chars(first, first + 2, rgb[size_t(i)], 16);
        if (error != std::errc() || end != first + 2)
            return std::nullopt;
    }
    return rgb;
}

} // namespace gaitsym
