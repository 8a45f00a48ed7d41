// stages (either way): a behaviour as a sequence of stages, the way seed 001 lays out its pole
// climbing (Fig. 8: scan, approach, stop, roll, climb). A stage holds signals — motor inputs,
// mostly — at the values of its expressions until its `until` condition holds; then the next
// stage begins. Expressions may use `stage_s`, the time since the stage began. Each start is
// logged to events.csv (`<name>,stage,<stage>`), `<name>.stage` carries the current stage's
// index, and summary.json reports when each began (`<name>.<stage>_s`, −1 if never).
#include <memory>

#include <fmt/format.h>

#include "neuroloop/core/signal_expression.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class stages final : public transfer_function {
public:
    explicit stages(const tf_args& a) : name_(a.spec.name) {
        if (a.spec.stages.empty())
            throw core::input_error(a.spec.loc, fmt::format("{}: no stages", name_), "stages: [{stage: <name>, until: <condition>, <signal>: <expression>, …}, …]");
        // no place of its own: the scene does not name it, so nobody reading it is no warning
        index_ = a.signals.declare_output(name_ + ".stage", a.who);
        const std::vector<std::pair<std::string, const double*>> locals{{"stage_s", &stage_s_}};
        for (std::size_t k = 0; k < a.spec.stages.size(); ++k) {
            const auto& st = a.spec.stages[k];
            stage s;
            const auto named = st.find("stage");
            if (named == st.end())
                throw core::input_error(st.empty() ? a.spec.stages_loc : st.begin()->second.loc, fmt::format("{}: stage {} has no name", name_, k + 1), "stage: <name>");
            s.name = named->second.text;
            for (const auto& other : stages_)
                if (other.name == s.name) throw core::input_error(named->second.loc, fmt::format("{}: a second stage '{}'", name_, s.name), "a name of its own");
            const std::string owner = fmt::format("{}.{}", name_, s.name);
            const auto until = st.find("until");
            if (until != st.end() && k + 1 == a.spec.stages.size())
                throw core::input_error(until->second.loc, fmt::format("{}: the last stage '{}' has an until, but no stage follows it", owner, s.name),
                                        "no until on the last stage, which lasts to the end of the trial");
            if (until != st.end())
                s.until = std::make_unique<core::signal_expression>(until->second.text, until->second.loc, owner, a.signals, a.who, locals);
            else if (k + 1 < a.spec.stages.size())
                throw core::input_error(named->second.loc, fmt::format("{}: stage '{}' never ends", owner, s.name), "until: <condition>, on every stage but the last");
            for (const auto& [key, value] : st)
                if (key != "stage" && key != "until")
                    s.holds.emplace_back(a.signals.declare_output(key, a.who, 0, value.loc),
                                         std::make_unique<core::signal_expression>(value.text, value.loc, owner, a.signals, a.who, locals));
            stages_.push_back(std::move(s));
        }
    }

    void run(tf_context& c) override {
        // a stage lasts at least one run, so its condition sees what the previous stage held
        if (!started_) {
            begin(0, c);
        } else {
            stage_s_ = core::to_s(c.now - began_);
            if (auto& until = stages_[current_].until; until && until->evaluate(c.signals) != 0) begin(current_ + 1, c);
        }
        for (auto& [out, value] : stages_[current_].holds) c.signals.write(out, value->evaluate(c.signals));
        c.signals.write(index_, static_cast<double>(current_));
    }

    std::vector<metric> metrics() const override {
        std::vector<metric> out;
        for (const auto& s : stages_) out.push_back({s.name + "_s", s.began_s});
        return out;
    }

private:
    struct stage {
        std::string name;
        std::unique_ptr<core::signal_expression> until;  ///< null: the last stage, which lasts
        std::vector<std::pair<std::size_t, std::unique_ptr<core::signal_expression>>> holds;
        double began_s = -1;
    };

    void begin(std::size_t k, tf_context& c) {
        current_ = k, began_ = c.now, stage_s_ = 0, started_ = true;
        stages_[k].began_s = core::to_s(c.now);
        c.log(name_, "stage", stages_[k].name);
    }

    std::string name_;
    std::vector<stage> stages_;
    std::size_t index_, current_ = 0;
    core::tick began_ = 0;
    double stage_s_ = 0;
    bool started_ = false;
};

}  // namespace

// declared before any transfer function is built, so that any of them may read what a stage
// holds; commands are left to their readers, so that one no joint reads is still caught
void declare_stage_signals(const transfer_function_spec& spec, core::signal_bus& signals) {
    if (spec.type != "stages") return;
    signals.declare(spec.name + ".stage");
    for (const auto& st : spec.stages)
        for (const auto& [key, value] : st)
            if (key != "stage" && key != "until" && key.rfind("cmd.", 0) != 0) signals.declare(key);
}

std::unique_ptr<transfer_function> make_stages(const tf_args& a) { return std::make_unique<stages>(a); }

}  // namespace neuroloop::loop
