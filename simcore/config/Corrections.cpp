// SPDX-License-Identifier: GPL-3.0-or-later
// Corrections: the table of corrections and the reading of a list of their names.
#include "Corrections.h"

#include "StringGrammar.h"

namespace gaitsym {

const std::array<CorrectionInfo, 9> &correctionTable()
{
    static const std::array<CorrectionInfo, 9> table = {{
        {Correction::MacStartFibre, "mac-start-fibre",
         "a MinettiAlexanderComplete muscle without InitialFibreLength starts with its fibre "
         "halfway between the shortest and the longest possible length",
         "the fibre starts where the serial and parallel elements' forces balance"},
        {Correction::MacPmechSign, "mac-pmech-sign",
         "a MinettiAlexanderComplete dump's PMECH column is -tension x velocity",
         "PMECH is velocity x tension, as for the other muscle types"},
        {Correction::MaeFirstStep, "mae-first-step",
         "a MinettiAlexanderExtended muscle without a parallel spring takes its first fibre "
         "velocity against a previous fibre length of -1 m, and its lengthening force is not "
         "capped at VMax",
         "the first step starts from the starting fibre length and lengthening is capped at "
         "VMax"},
        {Correction::UgmHeat, "ugm-heat",
         "UmbergerGerritsenMartin heat rates use the fast-twitch proportion where Umberger et "
         "al. (2003) use the percentage",
         "the maintenance heat and the shortening-heat weighting use the percentage"},
        {Correction::PidRestart, "pid-restart",
         "a PID controller's previous error is 0 when it restarts (a new setpoint or gain), so "
         "its derivative term kicks on that step",
         "the previous error is the current error when the controller restarts"},
        {Correction::PidTargetInterpolated, "pid-target-interpolated",
         "PIDTargetMatch takes the error against target value number (int)t, and 0 past the end "
         "of the list",
         "the error is against the targets interpolated at the time"},
        {Correction::WrapReaction, "wrap-reaction",
         "a CylinderWrap's cylinder takes the rope's pull as one force on its axis",
         "the cylinder takes the pull at the two tangent points"},
        {Correction::MacSerialStrain, "mac-serial-strain",
         "a MinettiAlexanderComplete serial element follows ParallelStrainModel",
         "the serial element follows SerialStrainModel"},
        {Correction::GlobalFirst, "global-first",
         "spring and damping constants of elements placed before GLOBAL are converted with a "
         "step size of 0",
         "they are converted with GLOBAL's IntegrationStepSize wherever GLOBAL stands"},
    }};
    return table;
}

const CorrectionInfo &correctionInfo(Correction c)
{
    return correctionTable()[size_t(c)];
}

CorrectionSet CorrectionSet::all()
{
    CorrectionSet set;
    for (const auto &info : correctionTable())
        set.add(info.correction);
    return set;
}

std::vector<std::string> CorrectionSet::names() const
{
    std::vector<std::string> out;
    for (const auto &info : correctionTable())
        if (has(info.correction))
            out.emplace_back(info.name);
    return out;
}

namespace {

std::string joined(const std::vector<std::string> &names, const char *separator)
{
    if (names.empty())
        return "none";
    std::string s;
    for (const auto &n : names)
        s += (s.empty() ? "" : separator) + n;
    return s;
}

} // namespace

std::string CorrectionSet::text() const
{
    return joined(names(), " ");
}

std::string CorrectionSet::displayText() const
{
    return joined(names(), ", ");
}

std::string knownCorrectionNames()
{
    std::string s;
    for (const auto &info : correctionTable())
        s += (s.empty() ? "" : ", ") + std::string(info.name);
    return s;
}

std::optional<CorrectionSet> parseCorrections(const std::string &text, std::string &error)
{
    CorrectionSet set;
    std::string name;
    auto take = [&]() {
        if (name.empty())
            return true;
        bool known = false;
        if (iequals(name, "all")) {
            set = CorrectionSet::all();
            known = true;
        } else if (iequals(name, "none")) {
            known = true;
        } else {
            for (const auto &info : correctionTable())
                if (iequals(name, info.name)) {
                    set.add(info.correction);
                    known = true;
                }
        }
        if (!known) {
            error = "unknown correction \"" + name + "\": expected none, all or names from " +
                    knownCorrectionNames() + ", separated by commas or spaces";
            return false;
        }
        name.clear();
        return true;
    };
    for (char c : text) {
        if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            if (!take())
                return std::nullopt;
        } else {
            name += c;
        }
    }
    if (!take())
        return std::nullopt;
    return set;
}

} // namespace gaitsym
