// SPDX-License-Identifier: GPL-3.0-or-later
// OptimiserApi: what `gaitsym optimise` asks of the run-time module libgaitsym-optimise.so
// (simcore/batch/PagmoOptimiser.cpp, linked with pagmo2), so that a plain run never loads
// pagmo, TBB or Boost. The module drives one pagmo2 algorithm a generation at a time and asks
// the program to score genomes; the program owns the files, the worker processes and the
// progress. Both sides are this build's code, so the interface is C++.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gaitsym {

struct OptimiserSettings {
    std::string algorithm;                                    // cmaes, de, sga or pso
    std::vector<std::pair<std::string, std::string>> options; // --algorithm-option KEY=VALUE
    std::vector<double> start;                                // the start genome's values
    std::vector<double> lowBounds, highBounds, standardDeviations;
    unsigned seed = 1;
    int populationSize = 32;
};

// How the module has its genomes scored. Scores are GaitSym's (maximised); NaN marks an
// evaluation that failed.
struct OptimiserCallbacks {
    // Scores many genomes at once (over the worker processes). False when the run is being
    // stopped (a signal) or the workers failed: the generation is abandoned.
    std::function<bool(const std::vector<std::vector<double>> &genomes,
                       std::vector<double> &scores)>
        scoreMany;
    // Scores one genome in this process: for a genome the algorithm asked for that the
    // recording pass did not predict (a cache miss).
    std::function<double(const std::vector<double> &genome)> scoreOne;
};

enum class GenerationOutcome { Done, Stopped, Failed };

class Optimiser {
public:
    virtual ~Optimiser() = default;
    // Generation 0: the start genome and populationSize - 1 genomes drawn uniformly within the
    // bounds, scored.
    virtual GenerationOutcome initialise(const OptimiserCallbacks &callbacks,
                                         std::string &error) = 0;
    // One generation of the algorithm. On anything but Done the state is that of before.
    virtual GenerationOutcome evolve(const OptimiserCallbacks &callbacks, std::string &error) = 0;
    // The scores of the current population (a failed evaluation: kFailedScore).
    virtual std::vector<double> populationScores() const = 0;
    // pagmo2's serialisation of the algorithm and the population.
    virtual bool save(std::string &bytes, std::string &error) const = 0;
    virtual bool restore(const std::string &bytes, std::string &error) = 0;
};

struct GaitsymOptimiseApi {
    int version; // kGaitsymOptimiseApiVersion
    // An optimiser for the settings, or null with the reason (an unknown algorithm or option,
    // a value pagmo2 refuses) in `error`.
    std::unique_ptr<Optimiser> (*create)(const OptimiserSettings &settings, std::string &error);
};

inline constexpr int kGaitsymOptimiseApiVersion = 1;
inline constexpr const char *kOptimiseModuleFile = "libgaitsym-optimise.so";
inline constexpr const char *kOptimiseApiSymbol = "gaitsym_optimise_api";

// The score pagmo2 sees for a failed evaluation is the worst finite one: GaitSym's score
// -DBL_MAX (pagmo2's objective +DBL_MAX).
inline constexpr double kFailedScore = -1.7976931348623157e308;

} // namespace gaitsym

extern "C" const gaitsym::GaitsymOptimiseApi *gaitsym_optimise_api();
