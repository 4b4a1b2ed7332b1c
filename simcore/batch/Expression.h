// SPDX-License-Identifier: GPL-3.0-or-later
// Expression: GaitSym 2014's expression language for genome templates (behaviour notes section
// 7), parsed once into a tree and evaluated for any number of genomes.
//
// The language, as GaitSym 2014's ExpressionParser reads it:
// - numbers in strtod's C-locale syntax, starting with a digit or '.' (so 1e-3 and 0x1p4 too);
// - a unary '-' before one operand, binding tighter than '^' (-2^2 is 4); unary '+' is ignored;
//   two '-' in a row are an error;
// - parentheses;
// - '^' (power, left to right), then '*' and '/' (left to right), then all of
//   + - & | = ! < > <= >= at one level, strictly left to right (2>1+1 is (2>1)+1 = 2). '&' and
//   '|' are "both" and "either" non-zero, '=' and '!' are equal and not equal, the comparisons
//   give 1 or 0;
// - g(i) and v(i): gene i counted from 0, with i rounded as (int)(i + 0.5), so -1.4 is gene 0;
// - sin(a), cos(a) (radians), if(c, a, b) (a when c is not 0, else b; only one is evaluated);
// - pi, and x, y, z as 0, 1, 2;
// - {a, b, c} (a vector), RotMat(...) (a matrix) and a postfix ' (transpose) are read but are
//   not numbers, so evaluating one is an error.
// Names are case-sensitive; a function's '(' follows its name directly.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gaitsym {

// A problem in an expression: what is wrong and where, as a byte offset in its text.
struct ExpressionError {
    std::string message;
    int offset = 0;
};

class Expression {
public:
    // Reads `text`; on failure returns nothing and fills `error`.
    static std::optional<Expression> parse(std::string_view text, ExpressionError &error);

    // The value for a genome; on failure (a gene index out of range, a vector where a number is
    // needed, an unknown name) returns nothing and fills `error`.
    std::optional<double> evaluate(std::span<const double> genes, ExpressionError &error) const;

    // One more than the highest gene index whose argument is a constant (g(3) needs 4 genes);
    // 0 when there is none. Indices that depend on genes are not counted.
    int constantGenesNeeded() const;

private:
    enum class Kind {
        Number,   // value
        Name,     // a name that is not a function: pi, x, y, z, or unknown
        Negate,   // -children[0]
        Binary,   // children[0] op children[1]
        Function, // name(children...)
        Vector,   // {children...}
        Transpose // children[0]'
    };
    struct Node {
        Kind kind = Kind::Number;
        int op = 0; // Binary: the operator character, or kLessEqual / kGreaterEqual
        double value = 0;
        std::string name;
        std::vector<int> children;
        int offset = 0; // where the node starts in the text
    };
    static constexpr int kLessEqual = '<' + 256;
    static constexpr int kGreaterEqual = '>' + 256;

    class Parser;
    struct Evaluation;

    std::vector<Node> m_nodes;
    int m_root = -1;
};

} // namespace gaitsym
