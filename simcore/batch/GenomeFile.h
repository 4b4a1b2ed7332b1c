// SPDX-License-Identifier: GPL-3.0-or-later
// GenomeFile: the two ways genomes reach a template. A genome file is GaitSym's GA format
// (behaviour notes section 7): the genome type, the gene count, then per gene its value, low
// bound, high bound and mutation standard deviation, and for type -2 a fifth number, the
// circular-mutation flag. A population file holds one genome per line for a batch.
#pragma once

#include "config/Diagnostics.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

struct Genome {
    int type = -1;
    std::vector<double> values; // what g(i) and v(i) give, used as given (even outside bounds)
    std::vector<double> lowBounds, highBounds, standardDeviations;
    std::vector<bool> circular; // type -2 only: each gene's circular-mutation flag
};

// Reads a genome file. Problems (a token that is not a number, a file that ends too soon) are
// located errors; type -2 adds a warning naming how GaitSym 2014's gaitsym -m read it.
// Anything after the last gene (the GA's fitness line) is not read.
std::optional<Genome> readGenomeText(const std::string &text, const std::string &fileName,
                                     DiagnosticList &diagnostics);
std::optional<Genome> readGenomeFile(const std::string &path, DiagnosticList &diagnostics,
                                     std::int64_t maxBytes = 256LL * 1024 * 1024);

// A genome file's text for `values` with the bounds, deviations, type and circular flags of
// `like` (the file an optimisation started from), each number printed with %.17g so that it is
// read back as the same double.
std::string genomeFileText(const Genome &like, const std::vector<double> &values);

// One genome of a population file.
struct PopulationRow {
    int row = 0;  // 1-based, counting genome lines only
    int line = 0; // in the file
    std::vector<double> genes;
};

// A population file: one genome per line, genes separated by tabs, commas or spaces, no header;
// '#' starts a comment that runs to the end of the line; blank lines are skipped. Rows may have
// different gene counts (a batch checks each against the template).
std::optional<std::vector<PopulationRow>> readPopulationText(const std::string &text,
                                                             const std::string &fileName,
                                                             DiagnosticList &diagnostics);
std::optional<std::vector<PopulationRow>>
readPopulationFile(const std::string &path, DiagnosticList &diagnostics,
                   std::int64_t maxBytes = 1024LL * 1024 * 1024);

} // namespace gaitsym
