// SPDX-License-Identifier: GPL-3.0-or-later
// CorrectionNotes: one note per correction not in force whose computation the model uses, so
// that a user sees where GaitSym 2014's numbers are being reproduced.
#pragma once

#include "ModelDescription.h"

namespace gaitsym {

// Notes the correction, citing the first element that uses it; `count` elements use it.
void noteCorrection(ModelDescription &model, Correction correction, const SourceLocation &where,
                    const std::string &element, const std::string &id,
                    const std::string &attribute, size_t count = 1);
// Every correction that is not in force and that some element of the model would change.
void noteCorrections(ModelDescription &model);

} // namespace gaitsym
