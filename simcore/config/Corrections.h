// SPDX-License-Identifier: GPL-3.0-or-later
// Corrections: the named corrections of GaitSym 2014's computations (behaviour notes section 9)
// that a model opts into with GLOBAL Corrections or the command line's --corrections. With none,
// every result is GaitSym 2014's; each correction changes one computation and nothing else.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

enum class Correction {
    MacStartFibre,         // MinettiAlexanderComplete's starting fibre length
    MacPmechSign,          // MinettiAlexanderComplete's PMECH dump column
    MaeFirstStep,          // MinettiAlexanderExtended without a parallel spring
    UgmHeat,               // UmbergerGerritsenMartin's heat rates
    PidRestart,            // the PID controllers' previous error after a restart
    PidTargetInterpolated, // PIDTargetMatch's error against the interpolated target
    WrapReaction,          // where the cylinder of a CylinderWrap takes the rope's pull
    MacSerialStrain,       // MinettiAlexanderComplete's serial strain model
    GlobalFirst,           // spring constants of elements placed before GLOBAL
};

struct CorrectionInfo {
    Correction correction;
    const char *name;        // as written in GLOBAL Corrections and --corrections
    const char *gaitsym2014; // what GaitSym 2014 computes (the default)
    const char *corrected;   // what the correction computes instead
};

// Every correction, in the order they are listed and written.
const std::array<CorrectionInfo, 9> &correctionTable();
const CorrectionInfo &correctionInfo(Correction c);

class CorrectionSet {
public:
    static CorrectionSet all();
    bool has(Correction c) const { return (m_bits >> unsigned(c)) & 1u; }
    void add(Correction c) { m_bits |= 1u << unsigned(c); }
    bool empty() const { return m_bits == 0; }
    // The names in force, in table order ("all" is never kept: it is expanded).
    std::vector<std::string> names() const;
    // The names separated by spaces, or "none": the form model-state files write.
    std::string text() const;
    // As text(), with commas, for messages and --check.
    std::string displayText() const;
    bool operator==(const CorrectionSet &) const = default;

private:
    unsigned m_bits = 0;
};

// Reads "none", "all", or names separated by commas and/or spaces, in any case (empty is
// none). An unknown name gives nothing, with `error` saying which name and listing the known
// ones.
std::optional<CorrectionSet> parseCorrections(const std::string &text, std::string &error);
// "mac-start-fibre, mac-pmech-sign, ...", for messages and --help.
std::string knownCorrectionNames();

} // namespace gaitsym
