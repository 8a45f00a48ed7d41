// `run` under mpirun: rank 0 runs the trial as a run on one rank would, with its brain's share;
// the other ranks build the same brain model, keep their share and serve rank 0 (loop/brain_ranks.hpp).
// They print nothing of their own: rank 0 reports for the run, including errors every rank meets.
#include <fmt/format.h>

#include "commands.hpp"
#include "neuroloop/core/error.hpp"
#include "neuroloop/core/interrupt.hpp"
#include "neuroloop/core/ranks.hpp"
#include "neuroloop/loop/brain_ranks.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::app {

int run_on_ranks(const run_args& a, const std::atomic<bool>& interrupt) {
    if (core::ranks::world().rank() == 0) {
        loop::first_rank_session session;
        const int code = run_command(a, interrupt, &session);
        return session.end(code);
    }
    std::shared_ptr<const loop::trial_model> model;
    int code = 0;
    try {
        const auto spec = read_run_scene(a);
        std::optional<std::uint64_t> seed;
        if (a.seed) seed = *a.seed;
        model = loop::build_trial(spec, {a.duration_s, seed, false});
    } catch (const core::input_error&) {
        code = core::exit_bad_input;
    } catch (const core::interrupted_error&) {
        code = core::exit_interrupted;
    } catch (const std::exception&) {
        code = 1;
    }
    return loop::serve_brain_rank(model, a.threads, code);
}

}  // namespace neuroloop::app
