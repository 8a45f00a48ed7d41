// Motor files → motor::motion_file. The format is documented in models/README.md.
#include "neuroloop/scenario/motion_file.hpp"

#include <algorithm>
#include <numbers>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"
#include "yaml_value.hpp"

namespace neuroloop::scenario {

namespace {

using joint_values = std::vector<std::pair<std::string, double>>;
using pose_table = std::vector<std::pair<std::string, joint_values>>;

constexpr double rad_per_deg = std::numbers::pi / 180;

// {joint: degrees, …} → (joint, radians) in file order
joint_values read_joints(const yaml_value& v) {
    joint_values out;
    for (const auto& [joint, angle] : v.entries()) out.emplace_back(joint, angle.as_number(-360, 360) * rad_per_deg);
    return out;
}

// overrides replace the pose's value of a joint, or add the joint
void apply_overrides(joint_values& to, const joint_values& overrides) {
    for (const auto& [joint, value] : overrides) {
        const auto it = std::find_if(to.begin(), to.end(), [&joint = joint](const auto& e) { return e.first == joint; });
        if (it != to.end())
            it->second = value;
        else
            to.emplace_back(joint, value);
    }
}

const joint_values& find_pose(const yaml_value& name_value, const pose_table& poses) {
    const std::string name = name_value.as_string();
    for (const auto& [pose, joints] : poses)
        if (pose == name) return joints;
    std::vector<std::string> names;
    for (const auto& p : poses) names.push_back(p.first);
    name_value.fail(fmt::format("unknown pose '{}'{}", name, core::did_you_mean(name, names)),
                    names.empty() ? "a pose defined under 'poses'" : "one of " + core::one_of(names));
}

motor::keyframe read_keyframe(const yaml_value& v, const pose_table& poses, double previous_at_s) {
    motor::keyframe k;
    k.loc = v.loc();
    const auto at = v.at("at_s");
    k.at_s = at.as_number(0);
    if (!(k.at_s > previous_at_s))
        at.fail(fmt::format("at_s {} does not come after the previous keyframe's {}", k.at_s, previous_at_s),
                "at_s increasing from keyframe to keyframe");
    const auto pose = v.get("pose");
    if (pose) k.joints_rad = find_pose(*pose, poses);
    const auto joints = v.get("joints");
    if (joints) apply_overrides(k.joints_rad, read_joints(*joints));
    if (const auto sound = v.get("sound")) {
        k.sound = sound->as_string();
        if (k.sound.empty()) sound->fail("empty sound name", "the name of a sound event");
    }
    if (!pose && !joints && k.sound.empty()) v.fail("keyframe does nothing", "'pose', 'joints' or 'sound'");
    v.finish();
    return k;
}

motor::motion_sequence read_sequence(const std::string& name, const yaml_value& v, const pose_table& poses) {
    motor::motion_sequence s;
    s.name = name;
    s.loc = v.loc();
    const auto keyframes = v.at("keyframes");
    double previous = -1;
    for (const auto& k : keyframes.items()) {
        s.keyframes.push_back(read_keyframe(k, poses, previous));
        previous = s.keyframes.back().at_s;
    }
    if (s.keyframes.empty()) keyframes.fail("no keyframes", "a list of at least one keyframe");
    if (const auto loop = v.get("loop_s")) {
        const auto ends = loop->items();
        if (ends.size() != 2) loop->fail(fmt::format("{} numbers given", ends.size()), "[start, end]");
        const double a = ends[0].as_number(), b = ends[1].as_number();
        if (!(a < b)) loop->fail(fmt::format("start {} is not before end {}", a, b), "[start, end] with start < end");
        const double first = s.keyframes.front().at_s, last = s.keyframes.back().at_s;
        if (a < first || b > last)
            loop->fail(fmt::format("[{}, {}] reaches outside the keyframes", a, b), fmt::format("a loop within [{}, {}]", first, last));
        s.loop_s = std::pair{a, b};
    }
    v.finish();
    return s;
}

}  // namespace

motor::motion_file read_motion_file(const std::string& file) {
    const auto root = yaml_value::load_file(file, {file}, "motor file");
    if (!root.is_map()) root.fail("not a motor file", "a map with 'robot', 'poses' and 'sequences'");
    motor::motion_file m;
    m.robot = root.at("robot").as_string();
    pose_table poses;
    if (const auto p = root.get("poses"))
        for (const auto& [name, joints] : p->entries()) poses.emplace_back(name, read_joints(joints));
    for (const auto& [name, seq] : root.at("sequences").entries()) m.sequences.push_back(read_sequence(name, seq, poses));
    if (const auto sounds = root.get("sounds")) m.sounds = read_sound_file(sounds->as_input_file(file, "sound file", core::max_text_bytes), sounds->loc());
    root.finish();
    return m;
}

}  // namespace neuroloop::scenario
