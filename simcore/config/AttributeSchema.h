// SPDX-License-Identifier: GPL-3.0-or-later
// AttributeSchema: one description of every element type's attributes (kind of value, need,
// default, unit, help, the Type and Strap values each applies to, the one-of groups), as plain
// data. It drives the element dialogs, and tst_attributeschema holds it against the parser.
#pragma once

#include <string>
#include <vector>

namespace gaitsym {

// What an attribute's value is, as the parser reads it.
enum class ValueKind {
    Identifier,       // the element's own ID: one name without white space
    Text,             // free text (a name fragment, a list of names)
    FileName,         // a file to read or write
    Number,           // one finite number
    NumberOrInfinity, // one number, or "infinity"
    PositiveNumber,   // one number greater than zero
    Angle,            // one number, radians unless it ends in d (degrees) or r (radians)
    Integer,          // one whole number
    Boolean,          // true, false, 1 or 0
    Restitution,      // true, false, or a number from 0 to 1
    Choice,           // one of `words`
    Reference,        // the ID of an earlier element of a kind in `words` ("World": the world)
    Vector3,          // "x y z"
    NumberList,       // `count` numbers (0: any number, at least one)
    Point,            // "x y z" or "BodyID x y z" (BodyID may be World)
    Direction,        // as Point, normalised; must not be zero
    Orientation,      // "w x y z" or "angle[d|r] x y z", optionally after "BodyID "
};

// Whether a file must give the attribute.
enum class Presence {
    Required,
    Optional,
    // Optional in this version, but GaitSym 2014 required it: dialogs always write it, so that
    // an edited file still loads there.
    RequiredIn2014,
};

// What the attribute is for.
enum class Use {
    Model,      // part of the model: dialogs show it
    ModelState, // written by model-state files to resume a run: dialogs may leave it alone
    Ignored,    // read for GaitSym 2014's files and without effect (a warning at most)
};

struct AttributeDescription {
    std::string name;         // as the parser asks for it; '#' stands for 0, 1, 2 ...
    ValueKind kind;
    Presence presence;
    std::string example;      // a valid value in the test models' frame (see the test)
    std::string defaultValue; // the value when absent, in words where it is not a value
    std::string unit;         // SI unit, or empty
    std::string help;         // one line, for a tooltip
    std::vector<std::string> types = {};  // the Type values it applies to (empty: every one)
    std::vector<std::string> straps = {}; // the Strap values it applies to (empty: every one)
    std::vector<std::string> words = {};  // Choice: allowed words; Reference: element kinds
    int count = 0;                        // NumberList: how many numbers (0: any)
    Use use = Use::Model;
};

// Attributes given together in place of another set: `Required` means exactly one
// alternative must be given, `Optional` at most one. Each alternative lists the attributes
// written together; an attribute may belong to several alternatives.
struct AttributeGroup {
    Presence presence;
    std::vector<std::vector<std::string>> alternatives;
    std::string help;
    std::vector<std::string> types = {};
    std::vector<std::string> straps = {};
};

struct ElementDescription {
    std::string name; // the XML element name, e.g. "JOINT"
    std::string help;
    std::vector<std::string> types;  // the allowed Type values (empty: no Type attribute)
    std::string defaultType;         // the Type assumed when it is absent (empty: required)
    std::vector<std::string> straps; // the allowed Strap values (empty: no Strap attribute)
    std::vector<AttributeDescription> attributes;
    std::vector<AttributeGroup> groups;
};

// Every element type the parser reads, in the order of the reference manual.
const std::vector<ElementDescription> &elementDescriptions();
// The element named `name` (exact case), or nullptr.
const ElementDescription *findElementDescription(const std::string &name);

// The attributes and groups that apply to an element of the given Type and Strap (empty for
// none; an empty Type means the element's default Type).
std::vector<const AttributeDescription *>
attributesFor(const ElementDescription &element, const std::string &type,
              const std::string &strap = "");
std::vector<const AttributeGroup *> groupsFor(const ElementDescription &element,
                                              const std::string &type,
                                              const std::string &strap = "");
// The description of `attribute` (case-insensitive, '#' matching a whole number), or nullptr.
const AttributeDescription *findAttribute(const ElementDescription &element,
                                          const std::string &type, const std::string &strap,
                                          const std::string &attribute);

// Whether `name` is the attribute `pattern` names ('#' matching one or more digits).
bool attributeNameMatches(const std::string &pattern, const std::string &name);
// The pattern's name for index n ("ViaPoint#" and 2 give "ViaPoint2").
std::string attributeName(const std::string &pattern, int index = 0);

bool isRequired(const AttributeDescription &attribute);
// Required here or in GaitSym 2014: the attributes a dialog always writes.
bool isAlwaysWritten(const AttributeDescription &attribute);
const char *valueKindName(ValueKind kind);

} // namespace gaitsym
