// SPDX-License-Identifier: GPL-3.0-or-later
// The main of a module's test executable: runs every registered test class of the module, or
// only the one that GAITSYM_TEST_CLASS names (for example GAITSYM_TEST_CLASS=TestMuscles
// tst_simcore someFunction, since a function name alone is looked for in every class).
#include "TestRegistry.h"

#include <QCoreApplication>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QByteArray only = qgetenv("GAITSYM_TEST_CLASS");
    int failures = 0;
    for (const auto &factory : gaitsym::test::registry()) {
        auto test = factory();
        if (!only.isEmpty() && only != test->metaObject()->className())
            continue;
        failures += QTest::qExec(test.get(), argc, argv);
    }
    return failures == 0 ? 0 : 1;
}
