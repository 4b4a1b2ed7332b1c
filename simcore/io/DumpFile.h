// SPDX-License-Identifier: GPL-3.0-or-later
// DumpFile: one tab-separated per-element output file, written a whole line at a time.
#pragma once

#include <cstdio>
#include <string>

namespace gaitsym {

class DumpFile {
public:
    // Creates the file at once, so that a folder that cannot be written is found before a run.
    DumpFile(std::string path, std::string header);
    ~DumpFile();
    DumpFile(const DumpFile &) = delete;
    DumpFile &operator=(const DumpFile &) = delete;

    const std::string &path() const { return m_path; }
    // Appends one row (without its newline); the file is created at the first row.
    void write(const std::string &row);
    void flush();
    bool failed() const { return m_failed; }
    std::string error() const { return m_error; }

private:
    std::string m_path;
    std::string m_header;
    std::FILE *m_file = nullptr;
    std::string m_buffer;
    bool m_failed = false;
    std::string m_error;
};

} // namespace gaitsym
