// SPDX-License-Identifier: GPL-3.0-or-later
// MovieWriter: the ffmpeg pipe.
#include "MovieWriter.h"

#include <QStandardPaths>

#include <filesystem>

namespace gaitsym::render {

std::string MovieWriter::findFfmpeg()
{
    return QStandardPaths::findExecutable("ffmpeg").toStdString();
}

std::string MovieWriter::ffmpegMissingMessage()
{
    return "making a movie needs ffmpeg, which is not installed. Install it with 'sudo apt-get "
           "install ffmpeg', or write frames (--frames DIR, or Record Frames) and make the "
           "movie from them later";
}

bool MovieWriter::start(const std::string &path, int width, int height, double fps,
                        std::string &error)
{
    const std::string ffmpeg = findFfmpeg();
    if (ffmpeg.empty()) {
        error = ffmpegMissingMessage();
        return false;
    }
    const std::filesystem::path movie(path);
    m_path = path;
    m_partial =
        (movie.parent_path() / (movie.stem().string() + ".partial" + movie.extension().string()))
            .string();
    m_width = width;
    m_height = height;
    m_process = std::make_unique<QProcess>();
    m_process->setProcessChannelMode(QProcess::ForwardedErrorChannel);
    m_process->start(QString::fromStdString(ffmpeg), {"-hide_banner",
                                                      "-loglevel",
                                                      "error",
                                                      "-y",
                                                      "-f",
                                                      "rawvideo",
                                                      "-pix_fmt",
                                                      "rgb24",
                                                      "-s",
                                                      QString("%1x%2").arg(width).arg(height),
                                                      "-r",
                                                      QString::number(fps, 'g', 12),
                                                      "-i",
                                                      "-",
                                                      "-an",
                                                      "-vf",
                                                      "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                                      "-c:v",
                                                      "libx264",
                                                      "-pix_fmt",
                                                      "yuv420p",
                                                      QString::fromStdString(m_partial)});
    if (!m_process->waitForStarted(10000)) {
        error = "ffmpeg (" + ffmpeg + ") did not start";
        m_process.reset();
        return false;
    }
    return true;
}

bool MovieWriter::addFrame(const QImage &frame, std::string &error)
{
    if (!m_process)
        return false;
    const QImage image = frame.convertToFormat(QImage::Format_RGB888);
    if (image.width() != m_width || image.height() != m_height) {
        error = "a movie frame has a different size from the first";
        return false;
    }
    for (int y = 0; y < image.height(); ++y)
        m_process->write(reinterpret_cast<const char *>(image.constScanLine(y)),
                         qint64(image.width()) * 3);
    while (m_process->bytesToWrite() > 0)
        if (!m_process->waitForBytesWritten(30000)) {
            error = "ffmpeg stopped taking frames: " + m_process->errorString().toStdString();
            return false;
        }
    return true;
}

bool MovieWriter::finish(std::string &error)
{
    if (!m_process)
        return false;
    m_process->closeWriteChannel();
    m_process->waitForFinished(-1);
    const bool encoded =
        m_process->exitStatus() == QProcess::NormalExit && m_process->exitCode() == 0;
    m_process.reset();
    std::error_code ec;
    if (!encoded) {
        error = "ffmpeg could not make the movie " + m_path;
        std::filesystem::remove(m_partial, ec);
        return false;
    }
    std::filesystem::rename(m_partial, m_path, ec);
    if (ec) {
        error = "cannot rename " + m_partial + " to " + m_path + ": " + ec.message();
        return false;
    }
    return true;
}

MovieWriter::~MovieWriter()
{
    if (!m_process)
        return;
    m_process->kill();
    m_process->waitForFinished(5000);
    std::error_code ignored;
    std::filesystem::remove(m_partial, ignored);
}

} // namespace gaitsym::render
