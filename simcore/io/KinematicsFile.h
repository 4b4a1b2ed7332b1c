// SPDX-License-Identifier: GPL-3.0-or-later
// KinematicsFile: the kinematics file of GaitSym 2014 (-K to write, -J to replay): a header,
// then per row the time and each body's X Y Z Q0 Q1 Q2 Q3, bodies in alphabetical order.
#pragma once

#include "config/Diagnostics.h"
#include "model/Body.h"

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace gaitsym {

class KinematicsWriter {
public:
    KinematicsWriter(std::string path, std::vector<const Body *> bodies, int stride);
    ~KinematicsWriter();
    KinematicsWriter(const KinematicsWriter &) = delete;
    KinematicsWriter &operator=(const KinematicsWriter &) = delete;
    // Writes a row when stepCount is a multiple of the stride (a whole line at a time).
    void write(long long stepCount, double time);
    void flush();
    const std::string &error() const { return m_error; }

private:
    std::string m_path;
    std::vector<const Body *> m_bodies;
    int m_stride;
    std::FILE *m_file = nullptr;
    std::string m_buffer;
    std::string m_error;
};

struct KinematicsFrame {
    double time = 0;
    std::vector<std::array<double, 7>> poses; // per body: X Y Z Q0 Q1 Q2 Q3
};

struct KinematicsRecord {
    std::vector<KinematicsFrame> frames;
};

// Reads a kinematics file for the bodies with these IDs (alphabetical). Every problem (a
// header that does not name the model's bodies, a missing column, text where a number
// belongs) is a located error; the record is only usable when none was found.
KinematicsRecord readKinematicsFile(const std::string &path, const std::vector<std::string> &bodyIDs,
                                    DiagnosticList &diagnostics);

} // namespace gaitsym
