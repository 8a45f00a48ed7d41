// Robot files as ROS and Gazebo users have them: model:// and package:// URIs found the way
// those tools find them, the formats' optional limits and free joint placement, Collada meshes
// placed as Gazebo and RViz place them, link frames that match libsdformat's and urdfdom's, and
// the physics those files describe (a pendulum's period, a wheeled base that drives).
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sdf/sdf.hh>
#include <urdf_parser/urdf_parser.h>

#include "../test_util.hpp"
#include "collada_box.hpp"
#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/world/robot_model.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::world {
namespace {

using test::scoped_env;
using test::temp_dir;

const char* inertial = "<inertial><mass>1</mass><inertia><ixx>0.01</ixx><iyy>0.01</iyy><izz>0.01</izz></inertia></inertial>";

// a Gazebo model folder `name` holding model.config (listing `versions`, file by version) and those files
void gazebo_model(const temp_dir& d, const std::string& name, const std::vector<std::pair<std::string, std::string>>& versions, const std::string& sdf_body) {
    std::string config = "<?xml version=\"1.0\"?>\n<model>\n  <name>" + name + "</name>\n";
    for (const auto& [version, file] : versions) {
        config += fmt::format("  <sdf version=\"{}\">{}</sdf>\n", version, file);
        d.file(fmt::format("models/{}/{}", name, file), fmt::format("<?xml version=\"1.0\"?>\n<sdf version=\"{}\">\n{}</sdf>\n", version == "2.0" ? "1.9" : version, sdf_body));
    }
    d.file(fmt::format("models/{}/model.config", name), config + "</model>\n");
}

robot_spec robot_of(const std::string& file) {
    robot_spec r;
    r.name = "r", r.urdf = file;
    return r;
}

// a world of one robot (and a floor, if asked), advanced `seconds` by `each` loop steps, calling `every_step`
struct one_robot_world {
    core::signal_bus bus;
    std::unique_ptr<world> w;
    one_robot_world(robot_spec r, bool floor) {
        world_spec spec;
        if (floor) {
            object_spec ground;
            ground.name = "floor", ground.kind = "ground";
            spec.objects.push_back(ground);
        }
        spec.robots.push_back(std::move(r));
        w = std::make_unique<world>(spec, 1000, 1, bus);
        bus.publish();
    }
    double read(const std::string& signal) const { return bus.read(*bus.find(signal)); }
};

}  // namespace

TEST(RobotFiles, model_uris_are_found_through_gazebos_and_sdformats_paths_and_model_config_picks_the_newest_sdf_it_reads) {
    temp_dir d;
    d.file("models/bot/meshes/box.dae", test::collada_box("Z_UP", 1, {0, 0, 0}, {0.1, 0.2, 0.3}));
    const std::string body = fmt::format(R"(  <model name="bot">
    <link name="base">{}<visual name="v"><geometry><mesh><uri>model://bot/meshes/box.dae</uri></mesh></geometry></visual></link>
    <include><uri>model://wheel</uri><name>left</name><pose>0 0.2 0 0 0 0</pose></include>
    <joint name="axle" type="continuous"><parent>base</parent><child>left::rim</child><axis><xyz>0 1 0</xyz></axis></joint>
  </model>
)",
                                         inertial);
    // 1.5 is older and 2.0 newer than libsdformat 12 reads (1.9): model.sdf is the one
    gazebo_model(d, "bot", {{"1.5", "old.sdf"}, {"1.7", "model.sdf"}, {"2.0", "future.sdf"}}, body);
    d.file("models/bot/old.sdf", "not even XML");
    gazebo_model(d, "wheel", {{"1.7", "model.sdf"}}, fmt::format("  <model name=\"wheel\"><link name=\"rim\">{}</link></model>\n", inertial));
    for (const char* variable : {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "SDF_PATH"}) {
        SCOPED_TRACE(variable);
        const scoped_env path(variable, d / "nowhere" + ":" + d / "models");
        const auto r = load_robot_model("model://bot", {"scene.yaml", 3, 4});
        EXPECT_EQ(r.file, d / "models/bot/model.sdf");
        ASSERT_EQ(r.links.size(), 2u);
        EXPECT_EQ(r.links[1].name, "left::rim");  // the included model, scoped as Gazebo names it
        EXPECT_NEAR(r.joints.at(0).origin.translation().y(), 0.2, 1e-12);
        ASSERT_EQ(r.links[0].visuals.size(), 1u);
        EXPECT_EQ(r.links[0].visuals[0].mesh->file, d / "models/bot/meshes/box.dae");
        EXPECT_TRUE(std::isinf(r.joints[0].effort) && std::isinf(r.joints[0].velocity)) << "a continuous joint without <limit> is unlimited";
    }
    try {
        load_robot_model("model://bot", {"scene.yaml", 3, 4});
        ADD_FAILURE() << "found with no model path set";
    } catch (const core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("scene.yaml:3:4: 'model://bot': model 'bot' not found"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("GAZEBO_MODEL_PATH"), std::string::npos) << e.what();
    }
}

TEST(RobotFiles, package_uris_find_a_package_by_the_name_in_its_package_xml_through_ros_package_path_and_ament_prefix_path) {
    temp_dir d;
    // MoveIt's layout: the folder panda_description is the package moveit_resources_panda_description
    const auto package = [&](const std::string& dir) {
        d.file(dir + "/package.xml", "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name>moveit_resources_panda_description</name>\n</package>\n");
        return d.file(dir + "/meshes/box.dae", test::collada_box("Z_UP", 1, {0, 0, 0}, {0.1, 0.1, 0.1}));
    };
    const std::string urdf = d.file("robot.urdf", R"(<robot name="p"><link name="l"><visual><geometry>
  <mesh filename="package://moveit_resources_panda_description/meshes/box.dae"/></geometry></visual></link></robot>
)");
    {
        const std::string mesh = package("ws/src/moveit_resources/panda_description");
        const scoped_env ros("ROS_PACKAGE_PATH", d / "ws/src");
        EXPECT_EQ(load_urdf(urdf, {}).links.at(0).visuals.at(0).mesh->file, mesh);
    }
    const std::string mesh = package("install/share/moveit_resources_panda_description");
    const scoped_env ament("AMENT_PREFIX_PATH", d / "install");
    EXPECT_EQ(load_urdf(urdf, {}).links.at(0).visuals.at(0).mesh->file, mesh);
}

TEST(RobotFiles, collada_meshes_keep_their_own_axes_and_unit_and_take_the_visuals_origin_and_scale_for_drawing_and_collision) {
    // the same 0.1 x 0.2 x 0.3 m box, written Z-up in metres and Y-up in centimetres: Gazebo and
    // RViz take a Collada file's vertices in its own axes whatever <up_axis> says, scaled by <unit>
    temp_dir d;
    d.file("z_up.dae", test::collada_box("Z_UP", 1, {0, 0, 0}, {0.1, 0.2, 0.3}));
    d.file("y_up.dae", test::collada_box("Y_UP", 0.01, {0, 0, 0}, {10, 20, 30}));
    const Eigen::Vector3d xyz(0.05, -0.1, 0.2), rpy(0.3, -0.5, 1.1), scale(2, 1, 0.5);
    const auto origin = fmt::format("<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>", xyz.x(), xyz.y(), xyz.z(), rpy.x(), rpy.y(), rpy.z());
    const auto geometry = [&](const char* file) { return fmt::format("<geometry><mesh filename=\"{}\" scale=\"{} {} {}\"/></geometry>", file, scale.x(), scale.y(), scale.z()); };
    const std::string urdf = d.file("r.urdf", fmt::format(R"(<robot name="r"><link name="l">
  <visual>{0}{1}</visual><collision>{0}{1}</collision>
  <visual>{0}{2}</visual><collision>{0}{2}</collision>
</link></robot>
)",
                                                          origin, geometry("z_up.dae"), geometry("y_up.dae")));
    const auto r = load_urdf(urdf, {});
    transform pose = transform::Identity();
    pose.translation() = xyz;
    pose.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
    const auto& l = r.links.at(0);
    ASSERT_EQ(l.visuals.size(), 2u);
    ASSERT_EQ(l.collisions.size(), 2u);
    for (const auto* s : {&l.visuals[0], &l.visuals[1], &l.collisions[0], &l.collisions[1]}) {
        ASSERT_TRUE(s->mesh);
        SCOPED_TRACE(s->mesh->file);
        // every vertex, placed in the link, is a corner of the box placed as the file says (1 mm
        // on a 0.3 m box also bounds the turn to a fraction of a degree)
        ASSERT_EQ(s->mesh->positions.size(), 8u);
        for (const auto& p : s->mesh->positions) {
            const Eigen::Vector3d file_corner = p.cast<double>().cwiseQuotient(scale);
            for (int k = 0; k < 3; ++k) {
                const double extent = Eigen::Vector3d(0.1, 0.2, 0.3)[k];
                EXPECT_TRUE(std::abs(file_corner[k]) < 1e-6 || std::abs(file_corner[k] - extent) < 1e-6) << file_corner.transpose();
            }
            const Eigen::Vector3d placed = s->origin * p.cast<double>(), expected = pose * scale.cwiseProduct(file_corner);
            EXPECT_LT((placed - expected).norm(), 1e-3);
        }
        EXPECT_NEAR(s->size.x(), 0.2, 1e-6);  // the scaled bounding box
        EXPECT_NEAR(s->size.y(), 0.2, 1e-6);
        EXPECT_NEAR(s->size.z(), 0.15, 1e-6);
    }
    EXPECT_NEAR(l.visuals[0].rgba[2], 0.9f, 1e-6) << "a visual without <material> takes the mesh's own colour";
}

TEST(RobotFiles, link_frames_at_rest_are_where_libsdformat_and_urdfdom_put_them) {
    temp_dir d;
    // poses relative to frames and other links, a joint away from its child's origin, an axis
    // expressed in the model's frame
    const std::string sdf = d.file("r.sdf", fmt::format(R"(<?xml version="1.0"?>
<sdf version="1.8">
  <model name="r">
    <frame name="mount"><pose>0.1 0.2 0.3 0 0 0.7</pose></frame>
    <link name="base"><pose>0 0 0.5 0.1 0 0</pose>{0}</link>
    <link name="arm"><pose relative_to="mount">0.4 0 0 0 0.3 0</pose>{0}</link>
    <link name="hand"><pose relative_to="arm">0 0.25 0 1.2 0 0</pose>{0}</link>
    <joint name="shoulder" type="revolute"><pose>0 0 0.05 0 0 0</pose><parent>base</parent><child>arm</child>
      <axis><xyz expressed_in="__model__">0 0 1</xyz><limit><lower>-1</lower><upper>1</upper></limit></axis></joint>
    <joint name="wrist" type="ball"><parent>arm</parent><child>hand</child></joint>
  </model>
</sdf>
)",
                                                        inertial));
    sdf::Root root;
    ASSERT_TRUE(root.Load(sdf).empty());
    one_robot_world sdf_world(robot_of(sdf), false);
    for (const char* name : {"base", "arm", "hand"}) {
        ignition::math::Pose3d p;
        ASSERT_TRUE(root.Model()->LinkByName(name)->SemanticPose().Resolve(p, "__model__").empty());
        const transform ours = sdf_world.w->link_pose("r", name);
        EXPECT_LT((ours.translation() - Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z())).norm(), 1e-3) << name;
        const Eigen::Quaterniond q(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z());
        EXPECT_LT(Eigen::AngleAxisd(Eigen::Quaterniond(ours.linear()).inverse() * q).angle(), M_PI / 180) << name;
    }
    // the URDF's: each link at its parent's frame composed with its joint's origin, by urdfdom
    const std::string urdf_text = R"(<robot name="u">
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="c"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="ab" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.1 0 0.3" rpy="0 0.4 0.2"/><axis xyz="0 1 0"/></joint>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0.2 0.1" rpy="0.5 0 0"/></joint>
</robot>
)";
    const auto model = urdf::parseURDF(urdf_text);
    ASSERT_TRUE(model);
    one_robot_world urdf_world(robot_of(d.file("u.urdf", urdf_text)), false);
    const auto in_root = [&](const std::string& link) {
        urdf::Pose total;  // identity
        for (auto l = model->getLink(link); l->parent_joint; l = l->getParent()) {
            urdf::Pose j = l->parent_joint->parent_to_joint_origin_transform, composed;  // urdfdom's operators are not const
            composed.rotation = j.rotation * total.rotation;
            composed.position = j.position + j.rotation * total.position;
            total = composed;
        }
        return total;
    };
    for (const char* name : {"a", "b", "c"}) {
        const auto p = in_root(name);
        const transform ours = urdf_world.w->link_pose("r", name);
        EXPECT_LT((ours.translation() - Eigen::Vector3d(p.position.x, p.position.y, p.position.z)).norm(), 1e-3) << name;
        EXPECT_LT(Eigen::AngleAxisd(Eigen::Quaterniond(ours.linear()).inverse() * Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)).angle(), M_PI / 180) << name;
    }
}

TEST(RobotFiles, a_pendulum_hinged_away_from_its_links_origin_swings_with_the_period_its_geometry_gives) {
    // the arm's frame is at its far end and its joint 0.8 m up from there (in the file's <pose>):
    // a compound pendulum of mass m, its centre d = 0.5 m below the hinge, I about the hinge
    // = I_c + m d², small swings of period 2π √(I / (m g d)); no <limit>: SDF's unlimited defaults
    temp_dir d;
    const double m = 2, izz_c = 0.09, dist = 0.5, g = 9.81;
    const std::string sdf = d.file("pendulum.sdf", fmt::format(R"(<?xml version="1.0"?>
<sdf version="1.8">
  <model name="pendulum">
    <link name="base">{0}</link>
    <link name="arm"><pose>0 0 -0.8 0 0 0</pose>
      <inertial><pose>0 0 0.3 0 0 0</pose><mass>{1}</mass><inertia><ixx>{2}</ixx><iyy>{2}</iyy><izz>0.01</izz></inertia></inertial></link>
    <joint name="hinge" type="revolute"><pose>0 0 0.8 0 0 0</pose><parent>base</parent><child>arm</child><axis><xyz>1 0 0</xyz></axis></joint>
  </model>
</sdf>
)",
                                                             inertial, m, izz_c));
    robot_spec r = robot_of(sdf);
    r.fixed_base = true, r.xyz_m = {0, 0, 2};
    r.initial_rad = {{"hinge", 0.05}};
    r.joint_controls = {{"hinge", {control_kind::passive}}};
    one_robot_world pendulum(r, false);
    std::vector<double> crossings;
    double last = pendulum.read("world.r.hinge.angle");
    for (core::tick t = 1000; t <= 8'000'000; t += 1000) {
        pendulum.w->advance(t, pendulum.bus), pendulum.bus.publish();
        const double q = pendulum.read("world.r.hinge.angle");
        if (last > 0 && q <= 0) crossings.push_back(core::to_s(t) - 1e-3 * q / (q - last));
        last = q;
    }
    ASSERT_GE(crossings.size(), 3u) << "it does not swing";
    const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    const double expected = 2 * M_PI * std::sqrt((izz_c + m * dist * dist) / (m * g * dist));
    EXPECT_NEAR(measured, expected, 0.02 * expected);
}

TEST(RobotFiles, a_wheeled_base_whose_wheel_joints_sit_off_the_wheels_drives_forward_as_its_wheels_turn) {
    // as Gazebo's pioneer2dx: wheel joints placed 3 cm along the axle from the wheels' centres,
    // no <limit>; both wheels turned at ω drive the base along +x at ω r
    temp_dir d;
    const double radius = 0.1, omega = 3;
    const auto wheel = [&](const char* name, double y) {
        return fmt::format(R"(<link name="{0}"><pose>0.1 {1} {2} -1.5707963 0 0</pose>{3}
      <collision name="c"><geometry><cylinder><radius>{2}</radius><length>0.04</length></cylinder></geometry></collision></link>
    <joint name="{0}_hinge" type="revolute"><pose>0 0 {4} 0 0 0</pose><parent>chassis</parent><child>{0}</child><axis><xyz expressed_in="__model__">0 1 0</xyz></axis></joint>)",
                           name, y, radius, inertial, y > 0 ? 0.03 : -0.03);
    };
    const std::string sdf = d.file("cart.sdf", fmt::format(R"(<?xml version="1.0"?>
<sdf version="1.8">
  <model name="cart">
    <link name="chassis"><pose>0 0 0.16 0 0 0</pose>{0}
      <collision name="c"><geometry><box><size>0.4 0.2 0.1</size></box></geometry></collision></link>
    <link name="castor"><pose>-0.15 0 0.04 0 0 0</pose>{0}<collision name="c"><geometry><sphere><radius>0.04</radius></sphere></geometry></collision></link>
    <joint name="castor_ball" type="ball"><parent>chassis</parent><child>castor</child></joint>
    {1}
    {2}
  </model>
</sdf>
)",
                                                           inertial, wheel("left", 0.17), wheel("right", -0.17)));
    robot_spec r = robot_of(sdf);
    r.joint_controls = {{"left_hinge", {control_kind::velocity}}, {"right_hinge", {control_kind::velocity}}};
    one_robot_world cart(r, true);
    cart.bus.write(*cart.bus.find("cmd.r.left_hinge"), omega);
    cart.bus.write(*cart.bus.find("cmd.r.right_hinge"), omega);
    cart.bus.publish();
    double x1 = 0;
    for (core::tick t = 1000; t <= 3'000'000; t += 1000) {
        cart.w->advance(t, cart.bus), cart.bus.publish();
        if (t == 1'000'000) x1 = cart.read("world.r.pos.x");
    }
    const double speed = (cart.read("world.r.pos.x") - x1) / 2;
    EXPECT_NEAR(speed, omega * radius, 0.05 * omega * radius);
    EXPECT_LT(std::abs(cart.read("world.r.pos.y")), 0.01) << "it does not drive straight";
}

TEST(RobotFiles, a_mimic_joint_follows_its_leader_and_has_no_command_of_its_own) {
    temp_dir d;
    const std::string link = R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";
    const std::string urdf = d.file("gripper.urdf", fmt::format(R"(<robot name="g">
  <link name="palm">{0}</link><link name="left">{0}</link><link name="right">{0}</link>
  <joint name="left_finger" type="revolute"><parent link="palm"/><child link="left"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
  <joint name="right_finger" type="revolute"><parent link="palm"/><child link="right"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/>
    <mimic joint="left_finger" multiplier="-2" offset="0.1"/></joint>
</robot>
)",
                                                                link));
    robot_spec r = robot_of(urdf);
    r.fixed_base = true;
    one_robot_world gripper(r, false);
    EXPECT_FALSE(gripper.bus.find("cmd.r.right_finger")) << "a mimic joint is not commanded";
    gripper.bus.write(*gripper.bus.find("cmd.r.left_finger"), 0.3);
    gripper.bus.publish();
    for (core::tick t = 1000; t <= 2'000'000; t += 1000) gripper.w->advance(t, gripper.bus), gripper.bus.publish();
    EXPECT_NEAR(gripper.read("world.r.left_finger.angle"), 0.3, 2e-3);
    EXPECT_NEAR(gripper.read("world.r.right_finger.angle"), -2 * 0.3 + 0.1, 5e-3);
}

}  // namespace neuroloop::world
