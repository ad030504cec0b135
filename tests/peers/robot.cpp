#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <utility>

#include "peer.hpp"

namespace peers {

namespace {

/// The joint elements' positions in the file: urdfdom orders a link's child joints by name.
std::map<std::string, int> joint_file_order(const std::string& urdf_path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(urdf_path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("TinyXML-2 could not read " + urdf_path);
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::runtime_error("no <robot> in " + urdf_path);
  std::map<std::string, int> order;
  for (const tinyxml2::XMLElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint"))
    if (const char* name = joint->Attribute("name"))
      order.emplace(name, static_cast<int>(order.size()));
  return order;
}

bool is_moving(const urdf::Joint& joint) {
  switch (joint.type) {
    case urdf::Joint::FIXED:
      return false;
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
    case urdf::Joint::PRISMATIC:
      return true;
    default:
      throw std::runtime_error("joint " + joint.name + " is neither fixed nor one-dof");
  }
}

}  // namespace

Robot describe_robot(const std::string& urdf_path, std::vector<std::string> joint_names) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error("urdfdom could not parse " + urdf_path);
  const std::map<std::string, int> file_order = joint_file_order(urdf_path);
  std::map<std::string, int> index;  // dyngen's index of each moving joint
  for (std::size_t i = 0; i < joint_names.size(); ++i)
    index.emplace(joint_names[i], static_cast<int>(i));
  Robot robot{urdf_path, std::move(joint_names), model->getRoot()->name, {}, {}, {}, {}};
  robot.parent.assign(robot.joint_names.size(), -2);

  // Depth first from the root, each link's joints in file order; `carrier` is the moving joint
  // (dyngen's index) whose link the current link is or is welded to.
  std::vector<urdf::JointConstSharedPtr> elements;  // every joint, fixed ones included
  const std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& link, int carrier) {
        robot.link_joint[link->name] = carrier;
        std::vector<urdf::JointSharedPtr> joints = link->child_joints;
        std::sort(joints.begin(), joints.end(), [&](const auto& a, const auto& b) {
          return file_order.at(a->name) < file_order.at(b->name);
        });
        for (const urdf::JointSharedPtr& joint : joints) {
          elements.push_back(joint);
          int child_carrier = carrier;
          if (is_moving(*joint)) {
            const auto found = index.find(joint->name);
            if (found == index.end())
              throw std::runtime_error(urdf_path + ": moving joint " + joint->name +
                                       " is not among the model's joints");
            robot.depth_first_joints.push_back(joint->name);
            robot.parent[static_cast<size_t>(found->second)] = carrier;
            child_carrier = found->second;
          }
          visit(model->getLink(joint->child_link_name), child_carrier);
        }
      };
  visit(model->getRoot(), -1);
  if (robot.depth_first_joints.size() != robot.joint_names.size())
    throw std::runtime_error(urdf_path + ": the model's joints are not the URDF's moving joints");

  // dyngen's tool: after the last joint in that order when it is on the last moving joint's link
  // (welded to it by fixed joints), else the last moving joint's link.
  const urdf::JointConstSharedPtr last_moving = *std::find_if(
      elements.rbegin(), elements.rend(), [](const auto& joint) { return is_moving(*joint); });
  const std::string& last_link = elements.back()->child_link_name;
  robot.tip_link = robot.link_joint.at(last_link) == index.at(last_moving->name)
                       ? last_link
                       : last_moving->child_link_name;
  return robot;
}

std::string urdf_without_geometry(const std::string& urdf_path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(urdf_path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("TinyXML-2 could not read " + urdf_path);
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::runtime_error("no <robot> in " + urdf_path);
  for (tinyxml2::XMLElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link"))
    for (const char* shape : {"visual", "collision"})
      while (tinyxml2::XMLElement* element = link->FirstChildElement(shape))
        link->DeleteChild(element);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

Eigen::VectorXd viscous_and_coulomb(const Eigen::VectorXd& damping, const Eigen::VectorXd& coulomb,
                                    const Eigen::VectorXd& v) {
  Eigen::VectorXd out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i)
    out[i] = damping[i] * v[i] + coulomb[i] * (v[i] > 0 ? 1.0 : v[i] < 0 ? -1.0 : 0.0);
  return out;
}

}  // namespace peers
