// SPDX-License-Identifier: GPL-3.0-or-later
// DumpFile: buffered, line-complete writing of dump rows.
#include "DumpFile.h"

#include <cerrno>
#include <cstring>

namespace gaitsym {

DumpFile::DumpFile(std::string path, std::string header)
    : m_path(std::move(path)), m_header(std::move(header))
{
    m_file = std::fopen(m_path.c_str(), "w");
    if (!m_file) {
        m_failed = true;
        m_error = std::strerror(errno);
        return;
    }
    m_buffer = m_header + "\n";
}

DumpFile::~DumpFile()
{
    flush();
    if (m_file)
        std::fclose(m_file);
}

void DumpFile::write(const std::string &row)
{
    if (m_failed)
        return;
    m_buffer += row;
    m_buffer += '\n';
    if (m_buffer.size() > (1 << 16))
        flush();
}

void DumpFile::flush()
{
    if (!m_file || m_buffer.empty())
        return;
    if (std::fwrite(m_buffer.data(), 1, m_buffer.size(), m_file) != m_buffer.size()) {
        m_failed = true;
        m_error = std::strerror(errno);
    }
    std::fflush(m_file);
    m_buffer.clear();
}

} // namespace gaitsym
