// SPDX-License-Identifier: GPL-3.0-or-later
// ImageCompare: the golden-image tolerance shared by the renderer and GUI tests.
#pragma once

#include <QImage>

#include <cstdlib>

namespace gaitsym::test {

// Pixels whose colour differs by more than `threshold` levels in some channel (every pixel
// when the sizes differ).
inline long long differingPixels(const QImage &a, const QImage &b, int threshold = 24)
{
    if (a.size() != b.size())
        return (long long)a.width() * a.height();
    long long n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            if (std::abs(qRed(p) - qRed(q)) > threshold ||
                std::abs(qGreen(p) - qGreen(q)) > threshold ||
                std::abs(qBlue(p) - qBlue(q)) > threshold)
                ++n;
        }
    return n;
}

// The golden-image tolerance: at most 0.2% of the pixels may differ.
inline long long allowedDifferingPixels(const QImage &image)
{
    return (long long)image.width() * image.height() / 500;
}

} // namespace gaitsym::test
