// SPDX-License-Identifier: GPL-3.0-or-later
// Expression: a recursive-descent reader that gives GaitSym 2014's ExpressionParser results
// (Expression.h lists the rules), and the evaluation of the tree it builds.
#include "Expression.h"

#include "CNumber.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gaitsym {

namespace {

bool isSpace(char c)
{
    // C's isspace in the "C" locale.
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

bool isNameStart(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '.' || c == '_';
}

bool isNameMiddle(char c)
{
    return isNameStart(c) || (c >= '0' && c <= '9');
}

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

std::string describe(const std::string &text, size_t pos)
{
    if (pos >= text.size())
        return "the end of the expression";
    return std::string("'") + text[pos] + "'";
}

std::string numberText(double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

// The number of arguments each built-in function takes (RotMat: 2 or 3).
bool argumentCountFits(const std::string &name, size_t count, std::string &expected)
{
    if (name == "sin" || name == "cos" || name == "g" || name == "v") {
        expected = "one argument";
        return count == 1;
    }
    if (name == "if") {
        expected = "three arguments: if(condition, value when not 0, value when 0)";
        return count == 3;
    }
    if (name == "RotMat") {
        expected = "two or three arguments";
        return count == 2 || count == 3;
    }
    return true; // an unknown function is an error only when it is evaluated, as in 2014
}

} // namespace

// Reads the text into nodes. Each parse function returns a node index, or -1 with m_error set.
class Expression::Parser {
public:
    Parser(std::string_view text, std::vector<Node> &nodes) : m_text(text), m_nodes(nodes) {}

    int parseAll(ExpressionError &error)
    {
        skipSpace();
        int root = m_pos >= m_text.size() ? fail(0, "the expression is empty") : parseSequence();
        if (root >= 0) {
            skipSpace();
            if (m_pos < m_text.size())
                root = fail(m_pos, "expected an operator or the end of the expression, found " +
                                       describe(m_text, m_pos));
        }
        if (root < 0)
            error = m_error;
        return root;
    }

private:
    std::string m_text; // a copy, so that strtod stops at its end
    std::vector<Node> &m_nodes;
    size_t m_pos = 0;
    ExpressionError m_error;

    int fail(size_t offset, const std::string &message)
    {
        m_error = {message, int(offset)};
        return -1;
    }
    void skipSpace()
    {
        while (m_pos < m_text.size() && isSpace(m_text[m_pos]))
            ++m_pos;
    }
    char peek()
    {
        skipSpace();
        return m_pos < m_text.size() ? m_text[m_pos] : '\0';
    }
    int add(Node node)
    {
        m_nodes.push_back(std::move(node));
        return int(m_nodes.size()) - 1;
    }
    int binary(int op, int left, int right, size_t offset)
    {
        Node n;
        n.kind = Kind::Binary;
        n.op = op;
        n.children = {left, right};
        n.offset = int(offset);
        return add(std::move(n));
    }

    // The lowest level: + - & | = ! < > <= >=, all of one precedence, left to right.
    int parseSequence()
    {
        int left = parseProduct();
        while (left >= 0) {
            const char c = peek();
            int op = 0;
            const size_t at = m_pos;
            if (c == '+' || c == '-' || c == '&' || c == '|' || c == '=' || c == '!') {
                op = c;
                ++m_pos;
            } else if (c == '<' || c == '>') {
                op = c;
                ++m_pos;
                // "<=" and ">=" only when '=' follows directly.
                if (m_pos < m_text.size() && m_text[m_pos] == '=') {
                    op += 256;
                    ++m_pos;
                }
            } else {
                break;
            }
            const int right = parseProduct();
            if (right < 0)
                return -1;
            left = binary(op, left, right, at);
        }
        return left;
    }

    // '*' and '/', left to right.
    int parseProduct()
    {
        int left = parsePower();
        while (left >= 0) {
            const char c = peek();
            if (c != '*' && c != '/')
                break;
            const size_t at = m_pos++;
            const int right = parsePower();
            if (right < 0)
                return -1;
            left = binary(c, left, right, at);
        }
        return left;
    }

    // '^', left to right (2^3^2 is 64).
    int parsePower()
    {
        int left = parseSigned();
        while (left >= 0 && peek() == '^') {
            const size_t at = m_pos++;
            const int right = parseSigned();
            if (right < 0)
                return -1;
            left = binary('^', left, right, at);
        }
        return left;
    }

    // Unary signs: '+' is ignored, one '-' negates the operand that follows (before '^' is
    // applied, so -2^2 is 4), a second '-' is an error as in GaitSym 2014.
    int parseSigned()
    {
        bool negate = false;
        size_t minusAt = 0;
        while (true) {
            const char c = peek();
            if (c == '+') {
                ++m_pos;
            } else if (c == '-') {
                if (negate)
                    return fail(m_pos, "a second unary '-' before one operand: GaitSym 2014 "
                                       "reads one; write -(-a)");
                negate = true;
                minusAt = m_pos++;
            } else {
                break;
            }
        }
        const int operand = parsePostfix();
        if (operand < 0 || !negate)
            return operand;
        Node n;
        n.kind = Kind::Negate;
        n.children = {operand};
        n.offset = int(minusAt);
        return add(std::move(n));
    }

    // An operand with any number of postfix transposes (').
    int parsePostfix()
    {
        int operand = parsePrimary();
        while (operand >= 0 && peek() == '\'') {
            Node n;
            n.kind = Kind::Transpose;
            n.children = {operand};
            n.offset = int(m_pos++);
            operand = add(std::move(n));
        }
        return operand;
    }

    // Arguments up to the closing character, separated by commas at this level.
    bool parseList(char close, std::vector<int> &items)
    {
        while (true) {
            skipSpace();
            if (m_pos < m_text.size() && (m_text[m_pos] == ',' || m_text[m_pos] == close)) {
                fail(m_pos, "an empty argument");
                return false;
            }
            const int item = parseSequence();
            if (item < 0)
                return false;
            items.push_back(item);
            const char c = peek();
            if (c == ',') {
                ++m_pos;
                continue;
            }
            if (c == close) {
                ++m_pos;
                return true;
            }
            fail(m_pos,
                 std::string("expected ',' or '") + close + "', found " + describe(m_text, m_pos));
            return false;
        }
    }

    int parsePrimary()
    {
        skipSpace();
        const size_t start = m_pos;
        if (m_pos >= m_text.size())
            return fail(m_pos, "expected a number, a name or '(' before the end of the "
                               "expression");
        const char c = m_text[m_pos];
        const char next = m_pos + 1 < m_text.size() ? m_text[m_pos + 1] : '\0';
        if (c == '(') {
            ++m_pos;
            if (peek() == ')')
                return fail(m_pos, "empty parentheses");
            const int inner = parseSequence();
            if (inner < 0)
                return -1;
            if (peek() != ')')
                return fail(m_pos >= m_text.size() ? start : m_pos,
                            m_pos >= m_text.size()
                                ? "this '(' is not closed"
                                : "expected ')', found " + describe(m_text, m_pos));
            ++m_pos;
            return inner;
        }
        if (isNameStart(c) && (c != '.' || isNameStart(next))) {
            Node n;
            n.offset = int(start);
            while (m_pos < m_text.size() && isNameMiddle(m_text[m_pos]))
                n.name += m_text[m_pos++];
            if (m_pos < m_text.size() && m_text[m_pos] == '(') {
                ++m_pos;
                n.kind = Kind::Function;
                if (!parseList(')', n.children))
                    return -1;
                std::string expected;
                if (!argumentCountFits(n.name, n.children.size(), expected))
                    return fail(start, n.name + " takes " + expected + ", and " +
                                           std::to_string(n.children.size()) + " were given");
                return add(std::move(n));
            }
            n.kind = Kind::Name;
            if (peek() == '(')
                return fail(m_pos, "a function's '(' must follow its name directly (" + n.name +
                                       "(...), not " + n.name + " (...))");
            return add(std::move(n));
        }
        if (c == '{') {
            ++m_pos;
            Node n;
            n.kind = Kind::Vector;
            n.offset = int(start);
            if (!parseList('}', n.children))
                return -1;
            return add(std::move(n));
        }
        if (isDigit(c) || c == '.') {
            char *end = nullptr;
            const char *begin = m_text.c_str() + m_pos;
            const double value = strtodC(begin, &end);
            if (end == begin)
                return fail(start, "could not read a number here");
            m_pos += size_t(end - begin);
            Node n;
            n.kind = Kind::Number;
            n.value = value;
            n.offset = int(start);
            return add(std::move(n));
        }
        if (c == ')' || c == ',' || c == '}' || c == '*' || c == '/' || c == '^' || c == '&' ||
            c == '|' || c == '=' || c == '!' || c == '<' || c == '>' || c == '\'')
            return fail(start,
                        "expected a number, a name or '(', found " + describe(m_text, start));
        return fail(start, "unrecognised character " + describe(m_text, start));
    }
};

std::optional<Expression> Expression::parse(std::string_view text, ExpressionError &error)
{
    Expression e;
    Parser parser(text, e.m_nodes);
    e.m_root = parser.parseAll(error);
    if (e.m_root < 0)
        return std::nullopt;
    return e;
}

// The tree walk for one genome. Every value is a double; a vector or matrix is an error where
// it is met, since no operation of the language turns one back into a number.
struct Expression::Evaluation {
    const std::vector<Node> &nodes;
    std::span<const double> genes;
    ExpressionError &error;

    std::optional<double> fail(const Node &n, const std::string &message)
    {
        error = {message, n.offset};
        return std::nullopt;
    }

    std::optional<double> value(int index)
    {
        const Node &n = nodes[size_t(index)];
        switch (n.kind) {
        case Kind::Number:
            return n.value;
        case Kind::Name:
            if (n.name == "pi")
                return M_PI;
            if (n.name == "x")
                return 0.0;
            if (n.name == "y")
                return 1.0;
            if (n.name == "z")
                return 2.0;
            return fail(n, "unknown name \"" + n.name +
                               "\" (the names are pi, x, y and z; genes are g(i) or v(i))");
        case Kind::Negate: {
            auto v = value(n.children[0]);
            if (!v)
                return v;
            return -1.0 * *v; // as GaitSym 2014 computes it
        }
        case Kind::Binary:
            return binary(n);
        case Kind::Function:
            return function(n);
        case Kind::Vector:
            return fail(n, "a vector ({...}) is not a number");
        case Kind::Transpose:
            return fail(n, "a transpose (') applies to a matrix and gives a matrix, not a number");
        }
        return fail(n, "internal error: unknown node");
    }

    std::optional<double> binary(const Node &n)
    {
        // Both sides are evaluated, as GaitSym 2014 does (no short cut for & and |).
        const auto a = value(n.children[0]);
        if (!a)
            return a;
        const auto b = value(n.children[1]);
        if (!b)
            return b;
        const double l = *a, r = *b;
        switch (n.op) {
        case '^':
            return std::pow(l, r);
        case '*':
            return l * r;
        case '/':
            return l / r;
        case '+':
            return l + r;
        case '-':
            return l - r;
        case '&':
            return l != 0 && r != 0 ? 1.0 : 0.0;
        case '|':
            return l != 0 || r != 0 ? 1.0 : 0.0;
        case '=':
            return l == r ? 1.0 : 0.0;
        case '!':
            return l != r ? 1.0 : 0.0;
        case '<':
            return l < r ? 1.0 : 0.0;
        case '>':
            return l > r ? 1.0 : 0.0;
        case kLessEqual:
            return l <= r ? 1.0 : 0.0;
        case kGreaterEqual:
            return l >= r ? 1.0 : 0.0;
        }
        return fail(n, "internal error: unknown operator");
    }

    std::optional<double> function(const Node &n)
    {
        if (n.name == "sin" || n.name == "cos") {
            const auto a = value(n.children[0]);
            if (!a)
                return a;
            return n.name == "sin" ? std::sin(*a) : std::cos(*a);
        }
        if (n.name == "if") {
            const auto condition = value(n.children[0]);
            if (!condition)
                return condition;
            return value(n.children[*condition != 0 ? 1 : 2]);
        }
        if (n.name == "g" || n.name == "v") {
            const auto a = value(n.children[0]);
            if (!a)
                return a;
            // GaitSym 2014 rounds with (int)(i + 0.5): -1.4 is gene 0, 2.5 is gene 3.
            const double shifted = *a + 0.5;
            const bool representable = shifted > -2147483649.0 && shifted < 2147483648.0;
            const long long gene = representable ? static_cast<long long>(int(shifted)) : -1;
            if (!representable || gene < 0 || gene >= static_cast<long long>(genes.size())) {
                std::string which =
                    representable ? "gene " + std::to_string(gene) : "gene " + numberText(*a);
                if (representable && double(gene) != *a)
                    which += " (" + numberText(*a) + " rounded as (int)(i + 0.5))";
                const std::string range = genes.empty()
                                              ? "the genome has no genes"
                                              : "the genome has " + std::to_string(genes.size()) +
                                                    (genes.size() == 1 ? " gene, " : " genes, ") +
                                                    n.name + "(0) to " + n.name + "(" +
                                                    std::to_string(genes.size() - 1) + ")";
                return fail(n, n.name + "(...) asks for " + which + ", and " + range);
            }
            return genes[size_t(gene)];
        }
        if (n.name == "RotMat")
            return fail(n, "RotMat(...) gives a matrix, not a number");
        return fail(n, "unknown function \"" + n.name +
                           "\" (the functions are g, v, sin, cos, if and RotMat)");
    }
};

std::optional<double> Expression::evaluate(std::span<const double> genes,
                                           ExpressionError &error) const
{
    Evaluation evaluation{m_nodes, genes, error};
    return evaluation.value(m_root);
}

int Expression::constantGenesNeeded() const
{
    int needed = 0;
    for (const Node &n : m_nodes) {
        if (n.kind != Kind::Function || (n.name != "g" && n.name != "v"))
            continue;
        // With no genes, an argument that evaluates is a constant one.
        ExpressionError ignored;
        Evaluation evaluation{m_nodes, {}, ignored};
        const auto a = evaluation.value(n.children[0]);
        if (!a)
            continue;
        const double shifted = *a + 0.5;
        if (shifted > -2147483649.0 && shifted < 2147483648.0 && int(shifted) >= 0)
            needed = std::max(needed, int(shifted) + 1);
    }
    return needed;
}

} // namespace gaitsym
