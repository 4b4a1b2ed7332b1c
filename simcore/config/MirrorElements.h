// SPDX-License-Identifier: GPL-3.0-or-later
// MirrorElements: the mirrored counterparts of a model's elements as model text (the window's
// Mirror command): IDs and references with Left and Right swapped, and every value mirrored as
// the attribute schema's kind of it says, with Mirror.h's reflection, the one the left/right
// sanity check compares with.
#pragma once

#include "ModelDescription.h"
#include "ModelReferences.h"

#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

struct MirrorOptions {
    std::string left = "Left", right = "Right"; // IOCONTROL SanityCheckLeft and Right
    int axis = 1;                               // SanityCheckAxis: 0 x, 1 y, 2 z
    // Whether DRIVERs are mirrored too, and the phase offset their mirrors get, as a fraction
    // of their cycle.
    bool drivers = false;
    double phaseOffset = 0.5;
    std::string graphicsRoot; // searched first for a mirrored GraphicFile (then the model's folder)
};

// The model's own strings and axis (IOCONTROL), or the defaults Left, Right and y; `drivers`,
// `phaseOffset` and `graphicsRoot` as in `base`.
MirrorOptions mirrorOptionsOf(const ModelDescription &model, MirrorOptions base = {});
// Whether the model names its sides (IOCONTROL SanityCheckLeft and SanityCheckRight).
bool hasMirrorStrings(const ModelDescription &model);

// The element kinds the command mirrors.
bool isMirrorable(const std::string &kind);

// Every BODY, MARKER, JOINT, GEOM and MUSCLE (and DRIVER with options.drivers) whose ID contains
// options.left, in file order.
std::vector<size_t> leftElements(const XmlDocument &doc, const MirrorOptions &options);

struct MirroredElement {
    size_t source = 0;                 // the original, in the document's elements
    std::optional<size_t> counterpart; // the existing element of its ID and kind it replaces
    std::string kind, sourceId, id;
    std::string text; // one element, written as the source is, with the mirrored values
};

struct MirrorPlan {
    std::vector<MirroredElement> elements; // in the sources' file order
    // Everything to change in the text: the mirrors replacing their counterparts or inserted
    // after their sources (after every element they name), and IOCONTROL's strings when the
    // model has none. Not overlapping; ranges in the text's UTF-16 units.
    std::vector<TextReplacement> edits;
    std::string text;                 // the model text with the edits made
    std::vector<std::string> skipped; // elements left alone, each with why
    std::string problem;              // not empty: nothing can be done, and why
    size_t replaced() const;
};

// Mirrors `sources` (indices into model.document.elements) of `text`, the text `model` was
// parsed from (with no errors), together: a mirror names the mirrors of the sources it names,
// whose frames are then exact mirrors. A source whose ID names neither side is skipped; a DRIVER
// is skipped unless options.drivers; a source of a kind that cannot be mirrored is skipped. A
// reference whose mirror is neither in the model nor among the sources is a problem, and so is a
// driver whose phase cannot be shifted (a Step driver; box cars of unequal cycles) and a result
// the parser refuses.
MirrorPlan planMirror(const std::string &text, const ModelDescription &model,
                      const std::vector<size_t> &sources, const MirrorOptions &options);

// The mirrored text of one element of the model (as planMirror writes it when it mirrors
// `mirroredSources` together); nothing, with the reason in `problem`, when it cannot be mirrored.
std::optional<std::string> mirroredElementText(const std::string &text,
                                               const ModelDescription &model, size_t element,
                                               const MirrorOptions &options,
                                               const std::vector<size_t> &mirroredSources,
                                               std::string &problem);

// The text with the replacements made (ranges in its UTF-16 units, not overlapping).
std::string replacedText(const std::string &text, std::vector<TextReplacement> replacements);

} // namespace gaitsym
