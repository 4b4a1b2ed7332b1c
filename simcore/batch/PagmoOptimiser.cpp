// SPDX-License-Identifier: GPL-3.0-or-later
// PagmoOptimiser: the run-time module libgaitsym-optimise.so. It drives a pagmo2 algorithm
// (cmaes, de, sga, pso_gen) one generation per evolve call and serialises it with pagmo2's own
// serialisation. pagmo2 minimises, so it sees the negated score. Algorithms without a batch
// evaluator are run twice a generation: first on copies, with a problem that records the
// genomes asked for, which are then scored together over the workers; then for real, with a
// problem that answers from those scores (a genome not recorded is scored in this process and
// counted). pso_gen takes a batch evaluator that scores over the workers directly.
#include "OptimiserApi.h"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/rng.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>
#include <pagmo/utils/generic.hpp>

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace gaitsym {

namespace {

// pagmo2's objective for a score: its negative, and the worst finite value for a failure.
double objectiveOf(double score)
{
    return std::isfinite(score) ? -score : DBL_MAX;
}

// pagmo2's exceptions say "function: ... where: FILE, LINE what: MESSAGE" over several lines: the
// message alone.
std::string messageOf(const std::exception &e)
{
    const std::string text = e.what();
    const size_t what = text.find("what: ");
    std::string message = what == std::string::npos ? text : text.substr(what + 6);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    return message;
}

// How the problem answers while a generation is evolved.
struct GenerationContext {
    enum class Mode { Record, Answer, Direct } mode = Mode::Direct;
    const OptimiserCallbacks *callbacks = nullptr;
    std::vector<std::vector<double>> recorded;        // Record: in the order asked, no repeats
    std::set<std::vector<double>> recordedSet;        // Record: to skip repeats
    std::map<std::vector<double>, double> objectives; // Answer: the recorded genomes' objectives
    bool stopped = false;
};

// The generation in progress (this process evolves one at a time, in one thread).
GenerationContext *gContext = nullptr;

// Thrown from inside pagmo2 when the workers say the run is being stopped.
struct StopGeneration {};

double scoreInProcess(const std::vector<double> &genome)
{
    if (!gContext || !gContext->callbacks)
        return std::nan("");
    return gContext->callbacks->scoreOne(genome);
}

} // namespace

// The genome as pagmo2's problem: the box of the start file's bounds, and a fitness that
// follows the generation's context. Only the bounds are serialised; the context is this run's.
struct GenomeProblem {
    std::vector<double> low, high;

    pagmo::vector_double fitness(const pagmo::vector_double &x) const
    {
        if (!gContext)
            return {objectiveOf(scoreInProcess(x))};
        switch (gContext->mode) {
        case GenerationContext::Mode::Record:
            if (gContext->recordedSet.insert(x).second)
                gContext->recorded.push_back(x);
            return {0.0};
        case GenerationContext::Mode::Answer: {
            const auto found = gContext->objectives.find(x);
            if (found != gContext->objectives.end())
                return {found->second};
            return {objectiveOf(scoreInProcess(x))};
        }
        case GenerationContext::Mode::Direct:
            break;
        }
        return {objectiveOf(scoreInProcess(x))};
    }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {low, high}; }
    std::string get_name() const { return "GaitSym genome (objective: the negated score)"; }
    pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }

    template <typename Archive> void serialize(Archive &archive, unsigned)
    {
        archive &low;
        archive &high;
    }
};

// pso_gen's batch evaluator: a generation's genomes scored together over the workers.
struct WorkerBatchEvaluator {
    pagmo::vector_double operator()(const pagmo::problem &problem,
                                    const pagmo::vector_double &flat) const
    {
        const size_t dimension = problem.get_nx();
        std::vector<std::vector<double>> genomes;
        for (size_t at = 0; at + dimension <= flat.size(); at += dimension)
            genomes.emplace_back(flat.begin() + long(at), flat.begin() + long(at + dimension));
        std::vector<double> scores;
        if (!gContext || !gContext->callbacks || !gContext->callbacks->scoreMany(genomes, scores) ||
            scores.size() != genomes.size()) {
            if (gContext)
                gContext->stopped = true;
            throw StopGeneration{};
        }
        pagmo::vector_double objectives;
        for (double s : scores)
            objectives.push_back(objectiveOf(s));
        return objectives;
    }
    std::string get_name() const { return "GaitSym worker processes"; }

    template <typename Archive> void serialize(Archive &, unsigned) {}
};

} // namespace gaitsym

PAGMO_S11N_PROBLEM_EXPORT(gaitsym::GenomeProblem)
PAGMO_S11N_BFE_EXPORT(gaitsym::WorkerBatchEvaluator)

namespace gaitsym {

namespace {

// pagmo2 2.18's pso_gen::serialize leaves out the particles' velocities (m_V) and the memory
// flag, so a pso_gen read back from its archive would start the next generation with new random
// velocities. The checkpoint carries them itself, reached through member pointers taken in an
// explicit instantiation (where access is not checked); a pagmo2 that renames them fails to
// compile here rather than resuming differently.
struct PsoVelocities {
    using type = std::vector<pagmo::vector_double> pagmo::pso_gen::*;
    friend type memberOf(PsoVelocities);
};
struct PsoMemory {
    using type = bool pagmo::pso_gen::*;
    friend type memberOf(PsoMemory);
};
template <typename Tag, typename Tag::type Member> struct MemberAccess {
    friend typename Tag::type memberOf(Tag) { return Member; }
};
template struct MemberAccess<PsoVelocities, &pagmo::pso_gen::m_V>;
template struct MemberAccess<PsoMemory, &pagmo::pso_gen::m_memory>;

// One option of an algorithm: pagmo2's parameter name, its kind and its default.
struct OptionSpec {
    const char *name;
    enum Kind { Real, Whole, Word } kind;
    const char *defaultValue;
};

const std::map<std::string, std::vector<OptionSpec>> kOptions = {
    {"cmaes",
     {{"cc", OptionSpec::Real, "-1"},
      {"cs", OptionSpec::Real, "-1"},
      {"c1", OptionSpec::Real, "-1"},
      {"cmu", OptionSpec::Real, "-1"},
      {"sigma0", OptionSpec::Real, ""}, // empty: from the genome's standard deviations
      {"ftol", OptionSpec::Real, "1e-6"},
      {"xtol", OptionSpec::Real, "1e-6"}}},
    {"de",
     {{"F", OptionSpec::Real, "0.8"},
      {"CR", OptionSpec::Real, "0.9"},
      {"variant", OptionSpec::Whole, "2"},
      {"ftol", OptionSpec::Real, "1e-6"},
      {"xtol", OptionSpec::Real, "1e-6"}}},
    {"sga",
     {{"cr", OptionSpec::Real, "0.9"},
      {"eta_c", OptionSpec::Real, "1"},
      {"m", OptionSpec::Real, "0.02"},
      {"param_m", OptionSpec::Real, "1"},
      {"param_s", OptionSpec::Whole, "2"},
      {"crossover", OptionSpec::Word, "exponential"},
      {"mutation", OptionSpec::Word, "polynomial"},
      {"selection", OptionSpec::Word, "tournament"}}},
    {"pso",
     {{"omega", OptionSpec::Real, "0.7298"},
      {"eta1", OptionSpec::Real, "2.05"},
      {"eta2", OptionSpec::Real, "2.05"},
      {"max_vel", OptionSpec::Real, "0.5"},
      {"variant", OptionSpec::Whole, "5"},
      {"neighb_type", OptionSpec::Whole, "2"},
      {"neighb_param", OptionSpec::Whole, "4"}}},
};

// The options that driving a generation at a time fixes.
const std::map<std::string, std::vector<std::string>> kFixedOptions = {
    {"cmaes", {"gen", "memory", "force_bounds", "seed"}},
    {"de", {"gen", "seed"}},
    {"sga", {"gen", "seed"}},
    {"pso", {"gen", "memory", "seed"}},
};

// The options' values by name, checked against the algorithm's list.
class OptionValues {
public:
    bool read(const std::string &algorithm,
              const std::vector<std::pair<std::string, std::string>> &given, std::string &error)
    {
        const auto &specs = kOptions.at(algorithm);
        for (const auto &s : specs)
            m_values[s.name] = s.defaultValue;
        for (const auto &option : given) {
            const std::string &key = option.first, &value = option.second;
            const auto spec = std::find_if(specs.begin(), specs.end(),
                                           [&](const OptionSpec &s) { return key == s.name; });
            if (spec == specs.end()) {
                const auto &fixed = kFixedOptions.at(algorithm);
                if (std::find(fixed.begin(), fixed.end(), key) != fixed.end()) {
                    error = "--algorithm-option " + key + ": " + algorithm + "'s " + key +
                            " is set by gaitsym optimise (one generation per evolve call; "
                            "--seed gives the seed)";
                    return false;
                }
                std::string names;
                for (const auto &s : specs)
                    names += (names.empty() ? "" : ", ") + std::string(s.name);
                error = "--algorithm-option " + key + "=" + value + ": " + algorithm +
                        " has no option " + key + " (its options: " + names + ")";
                return false;
            }
            const char *text = value.c_str();
            char *end = nullptr;
            errno = 0;
            if (spec->kind == OptionSpec::Real) {
                const double v = std::strtod(text, &end);
                if (value.empty() || *end || errno || !std::isfinite(v)) {
                    error = "--algorithm-option " + key + "=" + value + ": expected a number";
                    return false;
                }
            } else if (spec->kind == OptionSpec::Whole) {
                const unsigned long v = std::strtoul(text, &end, 10);
                if (value.empty() || *end || errno || value[0] == '-' || v > 0xffffffffUL) {
                    error = "--algorithm-option " + key + "=" + value +
                            ": expected a whole number (0 or more)";
                    return false;
                }
            } else if (value.empty()) {
                error = "--algorithm-option " + key + "=: expected a word";
                return false;
            }
            m_values[key] = value;
        }
        return true;
    }
    double real(const std::string &name) const { return std::strtod(text(name).c_str(), nullptr); }
    unsigned whole(const std::string &name) const
    {
        return unsigned(std::strtoul(text(name).c_str(), nullptr, 10));
    }
    const std::string &text(const std::string &name) const { return m_values.at(name); }

private:
    std::map<std::string, std::string> m_values;
};

// CMA-ES's initial step, when no sigma0 is given: pagmo2's cmaes scales each gene's axis by
// its bound width, so the step is the mean over the genes of standard deviation / width.
double sigmaFromDeviations(const OptimiserSettings &s)
{
    double sum = 0;
    int count = 0;
    for (size_t g = 0; g < s.start.size(); ++g) {
        const double width = s.highBounds[g] - s.lowBounds[g];
        if (width > 0 && std::isfinite(width) && s.standardDeviations[g] > 0) {
            sum += s.standardDeviations[g] / width;
            ++count;
        }
    }
    const double sigma = count > 0 ? sum / count : 0.5;
    return std::isfinite(sigma) && sigma > 0 ? sigma : 0.5;
}

pagmo::algorithm makeAlgorithm(const OptimiserSettings &s, const OptionValues &o)
{
    if (s.algorithm == "cmaes") {
        const double sigma0 = o.text("sigma0").empty() ? sigmaFromDeviations(s) : o.real("sigma0");
        return pagmo::algorithm(pagmo::cmaes(1u, o.real("cc"), o.real("cs"), o.real("c1"),
                                             o.real("cmu"), sigma0, o.real("ftol"), o.real("xtol"),
                                             true, true, s.seed));
    }
    if (s.algorithm == "de")
        return pagmo::algorithm(pagmo::de(1u, o.real("F"), o.real("CR"), o.whole("variant"),
                                          o.real("ftol"), o.real("xtol"), s.seed));
    if (s.algorithm == "sga")
        return pagmo::algorithm(pagmo::sga(
            1u, o.real("cr"), o.real("eta_c"), o.real("m"), o.real("param_m"), o.whole("param_s"),
            o.text("crossover"), o.text("mutation"), o.text("selection"), s.seed));
    pagmo::pso_gen pso(1u, o.real("omega"), o.real("eta1"), o.real("eta2"), o.real("max_vel"),
                       o.whole("variant"), o.whole("neighb_type"), o.whole("neighb_param"), true,
                       s.seed);
    pso.set_bfe(pagmo::bfe(WorkerBatchEvaluator{}));
    return pagmo::algorithm(std::move(pso));
}

// Sets the generation's context for as long as it lives.
class ContextScope {
public:
    ContextScope(GenerationContext &context) { gContext = &context; }
    ~ContextScope() { gContext = nullptr; }
};

class PagmoOptimiser final : public Optimiser {
public:
    PagmoOptimiser(const OptimiserSettings &settings, pagmo::algorithm algorithm)
        : m_settings(settings), m_algorithm(std::move(algorithm)),
          m_population(pagmo::problem(GenomeProblem{settings.lowBounds, settings.highBounds}), 0u,
                       settings.seed),
          m_batchEvaluated(settings.algorithm == "pso")
    {
    }

    GenerationOutcome initialise(const OptimiserCallbacks &callbacks, std::string &error) override
    {
        try {
            std::vector<std::vector<double>> genomes{m_settings.start};
            pagmo::detail::random_engine_type engine(m_settings.seed);
            while (int(genomes.size()) < m_settings.populationSize)
                genomes.push_back(
                    pagmo::random_decision_vector(m_population.get_problem(), engine));
            std::vector<double> scores;
            if (!callbacks.scoreMany(genomes, scores) || scores.size() != genomes.size())
                return GenerationOutcome::Stopped;
            pagmo::population population = m_population;
            for (size_t i = 0; i < genomes.size(); ++i)
                population.push_back(genomes[i], {objectiveOf(scores[i])});
            m_population = std::move(population);
        } catch (const std::exception &e) {
            error = std::string("pagmo2: ") + messageOf(e);
            return GenerationOutcome::Failed;
        }
        return GenerationOutcome::Done;
    }

    GenerationOutcome evolve(const OptimiserCallbacks &callbacks, std::string &error) override
    {
        GenerationContext context;
        context.callbacks = &callbacks;
        ContextScope scope(context);
        try {
            if (!m_batchEvaluated) {
                // The recording pass, on copies: which genomes will this generation ask for?
                context.mode = GenerationContext::Mode::Record;
                {
                    pagmo::algorithm trial = m_algorithm;
                    trial.evolve(m_population);
                }
                std::vector<double> scores;
                if (!callbacks.scoreMany(context.recorded, scores) ||
                    scores.size() != context.recorded.size())
                    return GenerationOutcome::Stopped;
                for (size_t i = 0; i < scores.size(); ++i)
                    context.objectives[context.recorded[i]] = objectiveOf(scores[i]);
                context.mode = GenerationContext::Mode::Answer;
            }
            pagmo::algorithm next = m_algorithm;
            pagmo::population evolved = next.evolve(m_population);
            m_algorithm = std::move(next);
            m_population = std::move(evolved);
        } catch (const StopGeneration &) {
            return GenerationOutcome::Stopped;
        } catch (const std::exception &e) {
            if (context.stopped)
                return GenerationOutcome::Stopped;
            error = std::string("pagmo2's ") + m_settings.algorithm + ": " + messageOf(e);
            return GenerationOutcome::Failed;
        }
        return GenerationOutcome::Done;
    }

    std::vector<double> populationScores() const override
    {
        std::vector<double> scores;
        for (const auto &f : m_population.get_f())
            scores.push_back(f.empty() ? kFailedScore : -f[0]);
        return scores;
    }

    bool save(std::string &bytes, std::string &error) const override
    {
        try {
            std::ostringstream stream;
            {
                boost::archive::binary_oarchive archive(stream);
                archive << m_algorithm;
                archive << m_population;
                if (const auto *pso = m_algorithm.extract<pagmo::pso_gen>()) {
                    const std::vector<pagmo::vector_double> &velocities =
                        pso->*memberOf(PsoVelocities{});
                    archive << velocities;
                }
            }
            bytes = stream.str();
        } catch (const std::exception &e) {
            error = std::string("the optimiser's state could not be serialised: ") + messageOf(e);
            return false;
        }
        return true;
    }

    bool restore(const std::string &bytes, std::string &error) override
    {
        try {
            std::istringstream stream(bytes);
            pagmo::algorithm algorithm;
            pagmo::population population;
            {
                boost::archive::binary_iarchive archive(stream);
                archive >> algorithm;
                archive >> population;
                if (auto *pso = algorithm.extract<pagmo::pso_gen>()) {
                    archive >> (pso->*memberOf(PsoVelocities{}));
                    pso->*memberOf(PsoMemory{}) = true;
                }
            }
            if (algorithm.get_name() != m_algorithm.get_name()) {
                error = "the checkpoint holds " + algorithm.get_name() + ", not " +
                        m_algorithm.get_name();
                return false;
            }
            if (!population.get_problem().is<GenomeProblem>() ||
                population.get_problem().get_nx() != m_settings.start.size()) {
                error = "the checkpoint's population is not of this genome";
                return false;
            }
            m_algorithm = std::move(algorithm);
            m_population = std::move(population);
        } catch (const std::exception &e) {
            error = std::string("the checkpoint cannot be read (pagmo2's serialisation: ") +
                    messageOf(e) + ")";
            return false;
        }
        return true;
    }

private:
    OptimiserSettings m_settings;
    pagmo::algorithm m_algorithm;
    pagmo::population m_population;
    bool m_batchEvaluated;
};

std::unique_ptr<Optimiser> create(const OptimiserSettings &settings, std::string &error)
{
    if (!kOptions.count(settings.algorithm)) {
        error = "there is no algorithm " + settings.algorithm + " (expected cmaes, de, sga or pso)";
        return nullptr;
    }
    OptionValues values;
    if (!values.read(settings.algorithm, settings.options, error))
        return nullptr;
    if ((settings.algorithm == "cmaes" || settings.algorithm == "de") &&
        settings.populationSize < 5) {
        error = settings.algorithm + " needs a population of at least 5 (--population-size " +
                std::to_string(settings.populationSize) + ")";
        return nullptr;
    }
    try {
        return std::make_unique<PagmoOptimiser>(settings, makeAlgorithm(settings, values));
    } catch (const std::exception &e) {
        error = "pagmo2 refuses the options of " + settings.algorithm + ": " + messageOf(e);
        return nullptr;
    }
}

const GaitsymOptimiseApi kApi = {kGaitsymOptimiseApiVersion, &create};

} // namespace

} // namespace gaitsym

extern "C" __attribute__((visibility("default"))) const gaitsym::GaitsymOptimiseApi *
gaitsym_optimise_api()
{
    return &gaitsym::kApi;
}
