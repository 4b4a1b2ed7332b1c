// SPDX-License-Identifier: GPL-3.0-or-later
// KinematicsFile: writing rows before each step (17 significant digits, tab after every value as
// GaitSym 2014 wrote them) and reading them back with located errors.
#include "KinematicsFile.h"

#include "config/StringGrammar.h"
#include "io/Columns.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace gaitsym {

namespace {
const char *const kColumns[] = {"_X", "_Y", "_Z", "_Q0", "_Q1", "_Q2", "_Q3"};
}

KinematicsWriter::KinematicsWriter(std::string path, std::vector<const Body *> bodies, int stride)
    : m_path(std::move(path)), m_bodies(std::move(bodies)), m_stride(stride)
{
    m_file = std::fopen(m_path.c_str(), "w");
    if (!m_file) {
        m_error = "cannot create the kinematics file " + m_path + ": " + std::strerror(errno);
        return;
    }
    m_buffer = "time\t";
    for (const Body *b : m_bodies)
        for (const char *c : kColumns)
            m_buffer += b->id() + c + "\t";
    m_buffer += "\n";
}

KinematicsWriter::~KinematicsWriter()
{
    flush();
    if (m_file)
        std::fclose(m_file);
}

void KinematicsWriter::write(long long stepCount, double time)
{
    if (!m_file || stepCount % m_stride != 0)
        return;
    char number[40];
    auto add = [&](double v) {
        const int n = std::snprintf(number, sizeof number, "%.17g\t", v);
        m_buffer.append(number, size_t(n));
    };
    add(time);
    for (const Body *b : m_bodies) {
        const Eigen::Vector3d p = b->position();
        const Eigen::Quaterniond q = b->orientation();
        for (double v : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()})
            add(v);
    }
    m_buffer += '\n';
    if (m_buffer.size() > (1 << 16))
        flush();
}

void KinematicsWriter::flush()
{
    if (!m_file || m_buffer.empty())
        return;
    if (std::fwrite(m_buffer.data(), 1, m_buffer.size(), m_file) != m_buffer.size())
        m_error = "writing the kinematics file " + m_path + ": " + std::strerror(errno);
    std::fflush(m_file);
    m_buffer.clear();
}

KinematicsRecord readKinematicsFile(const std::string &path, const std::vector<std::string> &bodyIDs,
                                    DiagnosticList &diagnostics)
{
    KinematicsRecord record;
    std::ifstream in(path);
    if (!in) {
        diagnostics.error({path, 0, 0}, "", "", "", "cannot open the kinematics file");
        return record;
    }
    std::string line;
    int lineNumber = 1;
    if (!std::getline(in, line)) {
        diagnostics.error({path, 1, 1}, "", "", "", "the kinematics file is empty: expected a "
                                                    "header line and rows");
        return record;
    }
    // The header must name this model's bodies in alphabetical order.
    const auto header = tokenize(line);
    const size_t columns = 1 + 7 * bodyIDs.size();
    if (header.size() != columns) {
        diagnostics.error({path, 1, 1}, "", "", "",
                          "the header has " + std::to_string(header.size()) +
                              " columns; this model's " + std::to_string(bodyIDs.size()) +
                              " bodies need " + std::to_string(columns) + " (time, then X Y Z Q0 "
                                                                          "Q1 Q2 Q3 per body)");
        return record;
    }
    for (size_t b = 0; b < bodyIDs.size(); ++b)
        for (size_t c = 0; c < 7; ++c) {
            const std::string expected = bodyIDs[b] + kColumns[c];
            if (header[1 + 7 * b + c] != expected) {
                diagnostics.error({path, 1, 0}, "", "", "",
                                  "header column " + std::to_string(2 + 7 * b + c) + " is \"" +
                                      header[1 + 7 * b + c] + "\": expected \"" + expected + "\"");
                return record;
            }
        }
    while (std::getline(in, line)) {
        ++lineNumber;
        if (trim(line).empty())
            continue;
        // Locate each field for messages.
        std::vector<std::pair<std::string, int>> fields;
        for (size_t i = 0; i < line.size();) {
            while (i < line.size() && (line[i] == '\t' || line[i] == ' ' || line[i] == '\r'))
                ++i;
            const size_t start = i;
            while (i < line.size() && line[i] != '\t' && line[i] != ' ' && line[i] != '\r')
                ++i;
            if (i > start)
                fields.emplace_back(line.substr(start, i - start), int(start + 1));
        }
        if (fields.size() != columns) {
            diagnostics.error({path, lineNumber, 1}, "", "", "",
                              "expected " + std::to_string(columns) + " numbers, found " +
                                  std::to_string(fields.size()));
            return record;
        }
        KinematicsFrame frame;
        frame.poses.resize(bodyIDs.size());
        for (size_t f = 0; f < columns; ++f) {
            auto v = parseNumber(fields[f].first);
            if (!v) {
                diagnostics.error({path, lineNumber, fields[f].second}, "", "", "",
                                  "expected a finite number, found \"" + fields[f].first + "\"");
                return record;
            }
            if (f == 0)
                frame.time = *v;
            else
                frame.poses[(f - 1) / 7][(f - 1) % 7] = *v;
        }
        record.frames.push_back(std::move(frame));
    }
    return record;
}

} // namespace gaitsym
