// ElementPlacement: where a new element goes in the model text, the IDs an element may refer
// to, and new unique IDs, worked out on a parse of the text.
#pragma once

#include "config/XmlReader.h"

#include <QString>

#include <cstdint>
#include <string>
#include <vector>

namespace gaitsym::gui {

struct Placement {
    std::int64_t position = 0; // just after the element the new one follows
    QString indentation;       // that element's indentation
};

// After the last element of its kind, and after every element it refers to.
Placement placementOf(const XmlDocument &document, const QString &text, const std::string &kind,
                      const std::vector<std::string> &referencedIds);
// The IDs of the elements of these kinds that start before `limit`, in file order.
std::vector<std::string> referableIds(const XmlDocument &document, std::int64_t limit,
                                      const std::vector<std::string> &kinds);
// `base` followed by the first number that makes an ID no element has.
std::string uniqueElementId(const XmlDocument &document, const std::string &base);
std::string elementIdOf(const XmlElement &element);

} // namespace gaitsym::gui
