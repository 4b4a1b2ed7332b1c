// SPDX-License-Identifier: GPL-3.0-or-later
// CommandLine: GaitSym 2014's command-line options (kept so existing scripts work) and ours.
#pragma once

#include "FrameOptions.h"
#include "config/ModelDescription.h"
#include "config/Plausibility.h"
#include "sim/Simulation.h"

#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

enum class DebugLevel {
    None = 0,
    Fitness = 1,
    Main = 2,
    Simulation = 10,
    Joint = 13,
    Contact = 14,
    CentreOfMass = 17,
    Xml = 18
};

struct CommandLineOptions {
    std::string configFile; // empty: the bundled example; with a genome, the template
    std::string genomeFile; // -m TEMPLATE -c GENOME, or -c TEMPLATE --genome GENOME
    std::string scoreFile;
    std::string graphicsRoot;
    std::optional<double> sanityTolerance; // --sanity-tolerance
    std::optional<CorrectionSet> corrections; // --corrections: overrides GLOBAL Corrections
    int debugLevel = 0;
    std::vector<int> debugLevels; // every -d given (names resolved)
    std::string debugFunctionFilter, debugNameFilter;
    std::vector<std::string> outputNames;
    double runTimeLimit = 0;
    std::optional<double> simulationTimeLimit;
    ModelStateSettings modelState;
    bool modelStateNamedByUser = false; // -M given: its name wins over GLOBAL's
    bool allowModelPaths = false;       // --allow-model-paths
    PlausibilityLimits plausibility;    // the lines of --check's plausibility checks
    std::vector<std::string> ignoredWarnings; // --ignore-warning
    bool newStyleInputs = false;
    bool quiet = false;
    bool check = false;
    bool strict = false;
    bool continueTime = false;
    std::string outputDirectory;
    ParseLimits limits;
    MeshLimits meshLimits;
    int displaySkip = 1;
    std::string kinematicsOutput; // -K
    std::string kinematicsInput;  // -J
    std::string summaryFile;      // --summary
    FrameOptions frames;          // --frames, --snapshot, --movie and the camera
};

struct CommandLineResult {
    enum Action { Run, Help, Version, Error } action = Run;
    std::string message;               // for Error: what is wrong
    std::vector<std::string> warnings; // accepted-but-ignored options
    CommandLineOptions options;
};

CommandLineResult parseCommandLine(const std::vector<std::string> &arguments);
std::string helpText();
// The debug levels with their names, for --help and -d NAME.
std::string debugLevelTable();

} // namespace gaitsym
