// SPDX-License-Identifier: GPL-3.0-or-later
// ResultMessage: an evaluation's result as bytes, the same on both sides of a pipe or an MPI
// message (the processes are the same program on machines of one kind, so numbers travel in
// their native form).
#pragma once

#include "Evaluator.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

struct ResultMessage {
    std::int32_t index = 0; // the row's place in the batch's list of rows
    EvaluationResult result;
};

inline void appendBytes(std::vector<char> &out, const void *data, size_t size)
{
    const char *p = static_cast<const char *>(data);
    out.insert(out.end(), p, p + size);
}

inline std::vector<char> encodeResult(const ResultMessage &m)
{
    std::vector<char> out;
    const EvaluationResult &r = m.result;
    const std::uint8_t failed = r.failed ? 1 : 0;
    appendBytes(out, &m.index, sizeof m.index);
    appendBytes(out, &r.fitness, sizeof r.fitness);
    appendBytes(out, &r.simulationTime, sizeof r.simulationTime);
    appendBytes(out, &r.steps, sizeof r.steps);
    appendBytes(out, &r.mechanicalEnergy, sizeof r.mechanicalEnergy);
    appendBytes(out, &r.metabolicEnergy, sizeof r.metabolicEnergy);
    appendBytes(out, &failed, sizeof failed);
    for (const std::string *s : {&r.endReason, &r.message}) {
        const std::uint32_t n = std::uint32_t(s->size());
        appendBytes(out, &n, sizeof n);
        appendBytes(out, s->data(), s->size());
    }
    return out;
}

inline std::optional<ResultMessage> decodeResult(const char *data, size_t size)
{
    ResultMessage m;
    EvaluationResult &r = m.result;
    size_t pos = 0;
    auto take = [&](void *to, size_t n) {
        if (pos + n > size)
            return false;
        std::memcpy(to, data + pos, n);
        pos += n;
        return true;
    };
    std::uint8_t failed = 0;
    if (!take(&m.index, sizeof m.index) || !take(&r.fitness, sizeof r.fitness) ||
        !take(&r.simulationTime, sizeof r.simulationTime) || !take(&r.steps, sizeof r.steps) ||
        !take(&r.mechanicalEnergy, sizeof r.mechanicalEnergy) ||
        !take(&r.metabolicEnergy, sizeof r.metabolicEnergy) || !take(&failed, sizeof failed))
        return std::nullopt;
    r.failed = failed != 0;
    for (std::string *s : {&r.endReason, &r.message}) {
        std::uint32_t n = 0;
        if (!take(&n, sizeof n) || pos + n > size)
            return std::nullopt;
        s->assign(data + pos, n);
        pos += n;
    }
    if (pos != size)
        return std::nullopt;
    return m;
}

} // namespace gaitsym
