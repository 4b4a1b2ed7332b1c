// SPDX-License-Identifier: GPL-3.0-or-later
// TestRegistry: lets each tst_*.cpp of a module register its Qt Test class, so that one
// executable per module runs them all.
#pragma once

#include <QObject>
#include <QTest>

#include <functional>
#include <memory>
#include <vector>

namespace gaitsym::test {

using TestFactory = std::function<std::unique_ptr<QObject>()>;

inline std::vector<TestFactory> &registry()
{
    static std::vector<TestFactory> factories;
    return factories;
}

template <typename T> struct Register {
    Register() { registry().push_back([] { return std::make_unique<T>(); }); }
};

} // namespace gaitsym::test

#define GAITSYM_REGISTER_TEST(Class) static gaitsym::test::Register<Class> registered##Class;
