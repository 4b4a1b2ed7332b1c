// SPDX-License-Identifier: GPL-3.0-or-later
// MovieWriter: streams frames to ffmpeg (H.264 in an MP4), which writes FILE.partial.EXT and
// is renamed to FILE when it has finished, so a movie is whole or absent. Used by the command
// line's --movie and the desktop application's Record Movie.
#pragma once

#include <QImage>
#include <QProcess>

#include <memory>
#include <string>

namespace gaitsym::render {

class MovieWriter {
public:
    // The ffmpeg on the PATH, or empty.
    static std::string findFfmpeg();
    // What to tell a user without ffmpeg.
    static std::string ffmpegMissingMessage();

    // Starts ffmpeg for frames of width × height at fps; false and a message when it cannot.
    bool start(const std::string &path, int width, int height, double fps, std::string &error);
    bool addFrame(const QImage &image, std::string &error);
    // Closes the stream, waits for ffmpeg and renames the movie into place.
    bool finish(std::string &error);
    bool active() const { return m_process != nullptr; }
    ~MovieWriter();

private:
    std::unique_ptr<QProcess> m_process;
    std::string m_path, m_partial;
    int m_width = 0, m_height = 0;
};

} // namespace gaitsym::render
