// GCC 12 warns inside its own AVX-512 intrinsics when Eigen's dense solvers are built with
// -march=native (a known false positive of -Wmaybe-uninitialized); before any include, as
// the intrinsics arrive with the first Eigen header
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "nef_function.hpp"

#include <fmt/format.h>
#include <muParser.h>

namespace neuroloop::brain {

namespace {

Eigen::MatrixXd rows_of(const std::vector<std::vector<double>>& rows, std::size_t width, const source_loc& loc, const char* what) {
    Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(width));
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (rows[k].size() != width)
            throw core::input_error(loc, fmt::format("sample {} has {} values of {}", k, rows[k].size(), what), fmt::format("{} values each", width));
        for (std::size_t d = 0; d < width; ++d) m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(d)) = rows[k][d];
    }
    return m;
}

Eigen::MatrixXd evaluate(const std::vector<std::string>& expressions, const Eigen::MatrixXd& points, const source_loc& loc) {
    std::vector<double> x(static_cast<std::size_t>(points.cols()));
    Eigen::MatrixXd y(points.rows(), static_cast<Eigen::Index>(expressions.size()));
    for (std::size_t k = 0; k < expressions.size(); ++k) {
        mu::Parser parser;
        try {
            for (std::size_t d = 0; d < x.size(); ++d) parser.DefineVar(fmt::format("x{}", d), &x[d]);
            parser.SetExpr(expressions[k]);
            for (Eigen::Index p = 0; p < points.rows(); ++p) {
                for (std::size_t d = 0; d < x.size(); ++d) x[d] = points(p, static_cast<Eigen::Index>(d));
                y(p, static_cast<Eigen::Index>(k)) = parser.Eval();
            }
        } catch (const mu::Parser::exception_type& e) {
            throw core::input_error(loc, fmt::format("function output {}: {} in '{}'", k, e.GetMsg(), expressions[k]),
                                    fmt::format("an expression of x0 … x{} in muparser syntax", x.size() - 1));
        }
    }
    if (!y.allFinite()) throw core::input_error(loc, "the function is not finite everywhere in the ensemble's radius", "a finite function");
    return y;
}

}  // namespace

fit_set function_targets(const nef_function_spec& f, const nef::ensemble& e, std::uint64_t rng_key) {
    using kind = nef_function_spec::kind;
    if (f.k == kind::samples) {
        if (f.sample_x.size() != f.sample_y.size() || f.sample_x.empty())
            throw core::input_error(f.loc, fmt::format("{} inputs and {} outputs given", f.sample_x.size(), f.sample_y.size()),
                                    "as many outputs as inputs, at least one");
        return {rows_of(f.sample_x, e.dimensions, f.loc, "x"), rows_of(f.sample_y, f.sample_y[0].size(), f.loc, "y")};
    }
    Eigen::MatrixXd points = nef::eval_points(e, nef::default_eval_points(e), rng_key);
    if (f.k == kind::identity) return {points, points};
    Eigen::MatrixXd targets = evaluate(f.expressions, points, f.loc);
    return {std::move(points), std::move(targets)};
}

Eigen::MatrixXd function_decoders(const nef_function_spec& f, const nef::ensemble& e, std::uint64_t rng_key) {
    const auto set = function_targets(f, e, rng_key);
    return nef::solve_decoders(nef::activities(e, set.points), set.targets);
}

}  // namespace neuroloop::brain
