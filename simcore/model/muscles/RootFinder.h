// SPDX-License-Identifier: GPL-3.0-or-later
// RootFinder: Brent's bracketing root finder (R. P. Brent, Algorithms for Minimization without
// Derivatives, 1973, ch. 4), used by the muscle models that balance their elements numerically.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaitsym {

// A zero of f in [a, b], where f(a) and f(b) have opposite signs (or one is zero), to within
// 4·eps·|x| + tolerance. Combines bisection, secant and inverse quadratic interpolation; no
// allocation, so it can run inside the step loop.
template <typename Function>
double findRootBrent(Function &&f, double a, double b, double tolerance, int maxIterations = 200) {
    const double eps = std::numeric_limits<double>::epsilon();
    double fa = f(a), fb = f(b);
    if (fa == 0)
        return a;
    if (fb == 0)
        return b;
    double c = a, fc = fa;
    double step = b - a, previousStep = step;
    for (int i = 0; i < maxIterations; ++i) {
        // Keep the root between b (the best estimate) and c.
        if ((fb > 0) == (fc > 0)) {
            c = a;
            fc = fa;
            step = previousStep = b - a;
        }
        if (std::abs(fc) < std::abs(fb)) {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const double tol = 2 * eps * std::abs(b) + 0.5 * tolerance;
        const double half = 0.5 * (c - b);
        if (std::abs(half) <= tol || fb == 0)
            return b;
        if (std::abs(previousStep) >= tol && std::abs(fa) > std::abs(fb)) {
            // Interpolate: secant when only two points are distinct, else inverse quadratic.
            double p, q;
            const double s = fb / fa;
            if (a == c) {
                p = 2 * half * s;
                q = 1 - s;
            } else {
                const double qa = fa / fc, r = fb / fc;
                p = s * (2 * half * qa * (qa - r) - (b - a) * (r - 1));
                q = (qa - 1) * (r - 1) * (s - 1);
            }
            if (p > 0)
                q = -q;
            else
                p = -p;
            // Accept the interpolation only if it falls well inside the bracket and shrinks.
            if (2 * p < std::min(3 * half * q - std::abs(tol * q), std::abs(previousStep * q))) {
                previousStep = step;
                step = p / q;
            } else {
                step = previousStep = half;
            }
        } else {
            step = previousStep = half;
        }
        a = b;
        fa = fb;
        b += std::abs(step) > tol ? step : (half > 0 ? tol : -tol);
        fb = f(b);
    }
    return b;
}

} // namespace gaitsym
