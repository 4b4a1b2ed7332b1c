// SPDX-License-Identifier: GPL-3.0-or-later
// ModelMutator: reads a fuzz input as a sequence of mutation instructions and applies them to one
// of a fixed set of valid models, attribute by attribute; shared by fuzz_mutate and its replay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gaitsym::fuzz {

// The valid models that mutations start from, in a fixed order (the first input byte picks
// one): the bundled examples, then the seeds in tests/fuzz/seeds/.
const std::vector<std::string> &seedModelNames();

// The model text after the mutations that `data` encodes. Input layout: one byte picks the
// seed model; then each instruction is an operation byte followed by its operands (element,
// attribute, token and value choices), each read from the input and taken modulo the number
// of choices, with missing bytes read as 0. At most kMaxInstructions are applied.
std::string mutatedModel(const std::uint8_t *data, std::size_t size);

constexpr int kMaxInstructions = 32;

} // namespace gaitsym::fuzz
