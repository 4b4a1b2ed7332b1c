// SPDX-License-Identifier: GPL-3.0-or-later
// TextLines: byte offsets of a UTF-8 text to 1-based lines and columns and back. Columns count
// UTF-16 code units, as the XML reader's do (config/XmlReader.cpp), so that a template's and a
// model's locations agree. The table keeps line starts only; the text is passed to each call.
#pragma once

#include <algorithm>
#include <string_view>
#include <utility>
#include <vector>

namespace gaitsym {

class TextLines {
public:
    TextLines() = default;
    explicit TextLines(std::string_view text)
    {
        m_starts.push_back(0);
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n')
                m_starts.push_back(i + 1);
    }

    // The line and column of the byte at `offset`.
    std::pair<int, int> locate(std::string_view text, size_t offset) const
    {
        offset = std::min(offset, text.size());
        const auto it = std::upper_bound(m_starts.begin(), m_starts.end(), offset);
        const size_t line = size_t(it - m_starts.begin()) - 1;
        int column = 1;
        for (size_t i = m_starts[line]; i < offset; ++i)
            column += units(static_cast<unsigned char>(text[i]));
        return {int(line) + 1, column};
    }

    // The byte offset of a line and column (clamped to the line and the text).
    size_t offset(std::string_view text, int line, int column) const
    {
        if (line < 1)
            return 0;
        if (size_t(line) > m_starts.size())
            return text.size();
        size_t i = m_starts[size_t(line) - 1];
        int c = 1;
        // One code point at a time, with its continuation bytes.
        while (c < column && i < text.size() && text[i] != '\n') {
            c += units(static_cast<unsigned char>(text[i]));
            ++i;
            while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80)
                ++i;
        }
        return i;
    }

private:
    // The UTF-16 units a byte adds: a lead byte of a 4-byte sequence adds two, the other lead
    // bytes one, continuation bytes none.
    static int units(unsigned char byte)
    {
        if ((byte & 0xC0) == 0x80)
            return 0;
        return byte >= 0xF0 ? 2 : 1;
    }

    std::vector<size_t> m_starts;
};

} // namespace gaitsym
