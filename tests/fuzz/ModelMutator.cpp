// SPDX-License-Identifier: GPL-3.0-or-later
// ModelMutator: the mutation instructions of fuzz_mutate. Each instruction changes one number
// to an extreme, one reference to another ID of the model, or drops, duplicates or moves one
// element or attribute, so that nearly every input is still a well-formed model file.
#include "ModelMutator.h"

#include "config/StringGrammar.h"
#include "config/XmlReader.h"

#include <QFile>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#ifndef GAITSYM_FUZZ_SEED_DIR
#error "GAITSYM_FUZZ_SEED_DIR must name the folder of the seed models"
#endif
#ifndef GAITSYM_FUZZ_EXAMPLES_DIR
#error "GAITSYM_FUZZ_EXAMPLES_DIR must name the folder of the bundled examples"
#endif

namespace gaitsym::fuzz {

namespace {

struct Attribute {
    std::string name, value;
};

struct Element {
    std::string name;
    std::vector<Attribute> attributes;
};

using Model = std::vector<Element>;

const char *const kSeedFiles[] = {
    GAITSYM_FUZZ_EXAMPLES_DIR "/hopper.xml",          GAITSYM_FUZZ_EXAMPLES_DIR "/walker.xml",
    GAITSYM_FUZZ_SEED_DIR "/forearm_muscles.xml",     GAITSYM_FUZZ_SEED_DIR "/joints_geoms.xml",
    GAITSYM_FUZZ_SEED_DIR "/straps_drivers.xml",      GAITSYM_FUZZ_SEED_DIR "/kinematic_match.xml",
    GAITSYM_FUZZ_SEED_DIR "/chimpanzee_left_leg.xml",
};

// Replacements for one number: huge, tiny, negative, zero, not a number, infinite.
const char *const kExtremes[] = {"1e308",
                                 "-1e308",
                                 "1.7976931348623157e308",
                                 "1e30",
                                 "-1e30",
                                 "1e12",
                                 "-1e12",
                                 "1e6",
                                 "1e-300",
                                 "4.9406564584124654e-324",
                                 "1e-12",
                                 "-1e-12",
                                 "1e-6",
                                 "0",
                                 "-0",
                                 "-1",
                                 "1",
                                 "2",
                                 "nan",
                                 "inf",
                                 "-inf",
                                 "Infinity",
                                 "-Infinity",
                                 "1e309"};

// Factors applied to one number, for values near the valid ones.
const double kFactors[] = {10, 0.1, -1, 1000, 0.001, 2, 0.5, 1 + 1e-9, 1e6, 1e-6};

const std::vector<Model> &seedModels()
{
    static const std::vector<Model> models = [] {
        std::vector<Model> loaded;
        for (const char *path : kSeedFiles) {
            QFile file(QString::fromUtf8(path));
            if (!file.open(QIODevice::ReadOnly)) {
                std::fprintf(stderr, "ModelMutator: cannot read the seed model %s\n", path);
                std::abort();
            }
            const QByteArray bytes = file.readAll();
            DiagnosticList diagnostics;
            const XmlDocument document =
                readXmlText(std::string(bytes.constData(), size_t(bytes.size())), path,
                            ParseLimits(), diagnostics);
            if (diagnostics.hasErrors()) {
                std::fprintf(stderr, "ModelMutator: the seed model %s has errors:\n%s", path,
                             diagnostics.formatAll().c_str());
                std::abort();
            }
            Model model;
            for (const XmlElement &e : document.elements) {
                Element element{e.name, {}};
                for (const XmlAttribute &a : e.attributes)
                    element.attributes.push_back({a.name, a.value});
                model.push_back(std::move(element));
            }
            loaded.push_back(std::move(model));
        }
        return loaded;
    }();
    return models;
}

// The fuzz input, read one choice at a time; past its end every choice is 0.
class Instructions {
public:
    Instructions(const std::uint8_t *data, std::size_t size) : m_data(data), m_size(size) {}
    bool done() const { return m_position >= m_size; }
    std::size_t byte() { return m_position < m_size ? m_data[m_position++] : 0; }
    // A choice among n (n > 0): two bytes, enough for every element of a seed model.
    std::size_t choose(std::size_t n) { return ((byte() << 8) | byte()) % n; }
    std::size_t chooseSmall(std::size_t n) { return byte() % n; }

private:
    const std::uint8_t *m_data;
    std::size_t m_size;
    std::size_t m_position = 0;
};

std::vector<std::string> tokens(const std::string &value)
{
    std::vector<std::string> out;
    std::istringstream in(value);
    for (std::string t; in >> t;)
        out.push_back(t);
    return out;
}

std::string join(const std::vector<std::string> &parts)
{
    std::string out;
    for (const auto &p : parts)
        out += (out.empty() ? "" : " ") + p;
    return out;
}

bool isNumber(const std::string &token)
{
    return parseNumber(token).has_value() || parseAngleToken(token).has_value();
}

std::string fullPrecision(double v)
{
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

// Every ID the model defines, and World.
std::vector<std::string> modelIds(const Model &model)
{
    std::vector<std::string> ids{"World"};
    for (const Element &e : model)
        for (const Attribute &a : e.attributes)
            if (a.name == "ID")
                ids.push_back(a.value);
    return ids;
}

// The attribute an instruction works on, or nullptr when the element has none.
Attribute *chooseAttribute(Model &model, Instructions &in, std::size_t *elementIndex = nullptr)
{
    if (model.empty())
        return nullptr;
    const std::size_t e = in.choose(model.size());
    if (elementIndex)
        *elementIndex = e;
    auto &attributes = model[e].attributes;
    if (attributes.empty())
        return nullptr;
    return &attributes[in.chooseSmall(attributes.size())];
}

// The index of a number token in the value (any token when none is a number).
std::size_t chooseNumberToken(const std::vector<std::string> &parts, Instructions &in)
{
    std::vector<std::size_t> numbers;
    for (std::size_t i = 0; i < parts.size(); ++i)
        if (isNumber(parts[i]))
            numbers.push_back(i);
    if (numbers.empty())
        return in.chooseSmall(parts.size());
    return numbers[in.chooseSmall(numbers.size())];
}

enum Operation {
    ExtremeNumber,
    ScaleNumber,
    OtherId,
    DropElement,
    DuplicateElement,
    DropAttribute,
    ChangeTokenCount,
    MoveElement,
    CopyValue,
    OperationCount
};

void apply(Model &model, Instructions &in)
{
    const auto op = Operation(in.chooseSmall(OperationCount));
    switch (op) {
    case ExtremeNumber:
    case ScaleNumber: {
        Attribute *a = chooseAttribute(model, in);
        if (!a)
            return;
        auto parts = tokens(a->value);
        if (parts.empty())
            parts.push_back("0");
        const std::size_t t = chooseNumberToken(parts, in);
        if (op == ExtremeNumber) {
            parts[t] = kExtremes[in.chooseSmall(std::size(kExtremes))];
        } else {
            const double factor = kFactors[in.chooseSmall(std::size(kFactors))];
            auto v = parseNumber(parts[t]);
            if (!v)
                v = parseAngleToken(parts[t]);
            parts[t] = fullPrecision(v.value_or(1) * factor);
        }
        a->value = join(parts);
        return;
    }
    case OtherId: {
        Attribute *a = chooseAttribute(model, in);
        if (!a)
            return;
        const auto ids = modelIds(model);
        const std::string &id = ids[in.chooseSmall(ids.size())];
        auto parts = tokens(a->value);
        // A reference at the front of a value ("Body 0 0 1") is replaced; otherwise the value.
        if (parts.size() > 1 && !isNumber(parts[0]))
            parts[0] = id;
        else
            parts = {id};
        a->value = join(parts);
        return;
    }
    case DropElement:
        if (!model.empty())
            model.erase(model.begin() + std::ptrdiff_t(in.choose(model.size())));
        return;
    case DuplicateElement: {
        if (model.empty() || model.size() >= 400)
            return;
        const std::size_t e = in.choose(model.size());
        Element copy = model[e];
        // Half the copies get a new ID, so that they are more than a duplicate-ID error.
        if (in.chooseSmall(2) == 1)
            for (Attribute &a : copy.attributes)
                if (a.name == "ID")
                    a.value += "Copy";
        model.insert(model.begin() + std::ptrdiff_t(e) + 1, std::move(copy));
        return;
    }
    case DropAttribute: {
        std::size_t e = 0;
        Attribute *a = chooseAttribute(model, in, &e);
        if (a)
            model[e].attributes.erase(model[e].attributes.begin() +
                                      (a - model[e].attributes.data()));
        return;
    }
    case ChangeTokenCount: {
        Attribute *a = chooseAttribute(model, in);
        if (!a)
            return;
        auto parts = tokens(a->value);
        const std::size_t how = in.chooseSmall(3);
        if (parts.empty())
            return;
        const std::size_t t = in.chooseSmall(parts.size());
        if (how == 0)
            parts.erase(parts.begin() + std::ptrdiff_t(t));
        else if (how == 1)
            parts.insert(parts.begin() + std::ptrdiff_t(t), parts[t]);
        else
            parts.resize(t); // keeps the first t tokens
        a->value = join(parts);
        return;
    }
    case MoveElement: {
        if (model.size() < 2)
            return;
        const std::size_t from = in.choose(model.size());
        Element moved = std::move(model[from]);
        model.erase(model.begin() + std::ptrdiff_t(from));
        const std::size_t to = in.choose(model.size() + 1);
        model.insert(model.begin() + std::ptrdiff_t(to), std::move(moved));
        return;
    }
    case CopyValue: {
        // Another element's value of the same attribute name (a Type, a strap, a body...).
        Attribute *a = chooseAttribute(model, in);
        if (!a)
            return;
        std::vector<const Attribute *> same;
        for (const Element &e : model)
            for (const Attribute &b : e.attributes)
                if (b.name == a->name && &b != a)
                    same.push_back(&b);
        if (!same.empty())
            a->value = same[in.chooseSmall(same.size())]->value;
        return;
    }
    case OperationCount:
        return;
    }
}


} // namespace

const std::vector<std::string> &seedModelNames()
{
    static const std::vector<std::string> names(std::begin(kSeedFiles), std::end(kSeedFiles));
    return names;
}

std::string mutatedModel(const std::uint8_t *data, std::size_t size)
{
    const auto &seeds = seedModels();
    Instructions in(data, size);
    Model model = seeds[in.byte() % seeds.size()];
    for (int i = 0; i < kMaxInstructions && !in.done(); ++i)
        apply(model, in);
    std::string text = "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n";
    for (const Element &e : model) {
        text += "<" + e.name;
        for (const Attribute &a : e.attributes)
            text += " " + a.name + "=\"" + escapeXmlAttribute(a.value) + "\"";
        text += "/>\n";
    }
    return text + "</GAITSYMODE>\n";
}

} // namespace gaitsym::fuzz
