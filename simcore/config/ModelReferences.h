// SPDX-License-Identifier: GPL-3.0-or-later
// ModelReferences: where the elements of a model text name each other, read as the parser reads
// them, for the window's edits of the text: what else goes when an element is deleted, the
// replacements that rename an element, fresh IDs, and where a new element goes.
#pragma once

#include "XmlReader.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

// One place in the text where an element's ID is used. `text` below is always the text `doc`
// was read from (readXmlText's argument); ranges count UTF-16 code units in it, as TextRange does.
struct IdReference {
    size_t element = 0;   // the element whose attribute holds the reference
    size_t attribute = 0; // index into that element's attributes
    TextRange range;      // the ID token inside the attribute's raw value (see `exact`)
    std::string id;       // the ID, entities replaced
    int token = 0;        // which white-space separated token of the value it is (from 0)
    // The element kinds it may name, in the parser's look-up order (the first kind with an
    // earlier element of that ID wins).
    std::vector<std::string> kinds;
    // GLOBAL DistanceTravelledBodyID and INTERFACE TrackBodyID: settings, which may name a BODY
    // anywhere in the file and cannot go with it.
    bool setting = false;
    // False in an attribute the parser accepts without reading (a Target beside TargetID, a
    // Position of a BODY with Density, GaitSym 2014's Body2HingeAxis, ...): renamed with the
    // element, but nothing depends on it.
    bool read = true;
    // False when the raw value uses an entity declared in the document's DTD, whose raw
    // extent cannot be told apart: `range` is then the whole raw value.
    bool exact = true;
};

// Every reference in the document, in text order. The element's own ID is its definition, not
// a reference; "World" (the world, not an element) is not a reference either, and neither is a
// token the parser reads as a number.
// The element's ID as the parser registers it (one token), or empty.
std::string elementIdOf(const XmlElement &element);

std::vector<IdReference> findReferences(const XmlDocument &doc, const std::string &text);

// The element a reference names, as the parser resolves it: for each of its kinds in turn, the
// earlier element of that kind with the ID (the first one: a second is a duplicate, an error);
// settings look at the whole file. Nothing when it names no element.
std::optional<size_t> referencedElement(const XmlDocument &doc, const IdReference &reference);

// The references that name `element` (renamed with it, counted by dependentsOf).
std::vector<IdReference> referencesTo(const XmlDocument &doc, const std::string &text,
                                      size_t element);

// What goes with an element that is deleted.
struct Dependents {
    // Every element that names it, or names one of those, and so on: in file order, each
    // once, without `element` itself.
    std::vector<size_t> elements;
    // Settings naming a BODY that goes (GLOBAL DistanceTravelledBodyID, INTERFACE
    // TrackBodyID): they stay, and need another body.
    std::vector<IdReference> settings;
};
Dependents dependentsOf(const XmlDocument &doc, const std::string &text, size_t element);

// Replace `range` of the text with `text`.
struct TextReplacement {
    TextRange range;
    std::string text;
};

// The replacements that rename `element` to `newId`: its own ID and every reference that
// names it (inside position strings too; not references naming a same-named element of
// another kind), non-overlapping and in text order. A token written with entities is replaced
// whole; the new ID is written escaped for XML. Empty when the element has no ID. Check the new
// ID with idProblem first.
std::vector<TextReplacement> renameEdits(const XmlDocument &doc, const std::string &text,
                                         size_t element, const std::string &newId);

// What is wrong with `id` as the ID of an element of `kind` (e.g. "JOINT"), in words for the
// user; empty when nothing is. `self` is the element being renamed, whose own ID does not count
// as taken.
std::string idProblem(const XmlDocument &doc, const std::string &kind, const std::string &id,
                      std::optional<size_t> self = std::nullopt);
inline bool isValidId(const XmlDocument &doc, const std::string &kind, const std::string &id,
                      std::optional<size_t> self = std::nullopt)
{
    return idProblem(doc, kind, id, self).empty();
}

// An ID no element uses, for a copy of an element called `base`: `base` itself when it is free,
// else "Knee_2", "Knee_3" ... (a base that already ends in "_<number>" counts on from it).
std::string uniqueId(const XmlDocument &doc, const std::string &base);

// Where a new element goes.
struct Insertion {
    // Just after the end of the element it follows (or after the root's start tag); the caller
    // writes a line break and `indentation` before the new element.
    std::int64_t position = -1;
    std::string indentation; // that of the element it follows (or of the first element)
};
// For a new element of `kind` naming `referencedIds`: after the last element of its kind, or
// with none, after the last element of the nearest kind before it in a GaitSym file (STATE,
// IOCONTROL, GLOBAL, INTERFACE, ENVIRONMENT, BODY, MARKER, JOINT, GEOM, MUSCLE, REPORTER,
// DATATARGET, CONTROLLER, DRIVER: the manual's order, each kind after those it may name); and
// always after every element with one of those IDs, so that every reference points earlier.
Insertion insertionPoint(const XmlDocument &doc, const std::string &text, const std::string &kind,
                         const std::vector<std::string> &referencedIds);

// The IDs an element before text position `before` may name, for `kinds` as the schema's
// Reference words give them (e.g. {"BODY", "World"}): "World" first when listed, then the IDs
// of the earlier elements of those kinds, in file order, each once.
std::vector<std::string> referableIds(const XmlDocument &doc, std::int64_t before,
                                      const std::vector<std::string> &kinds);
// The same for attribute `attribute` of `element`, its kinds taken from the attribute schema (a
// position string may name a BODY or World; settings, any BODY in the file).
std::vector<std::string> referableIds(const XmlDocument &doc, size_t element,
                                      const std::string &attribute);

} // namespace gaitsym
