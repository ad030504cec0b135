#include <urdf_parser/urdf_parser.h>

#include <stdexcept>
#include <utility>

#include "peer.hpp"

namespace peers {

Robot describe_robot(const std::string& urdf_path, std::vector<std::string> joint_names) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error("urdfdom could not parse " + urdf_path);
  Robot robot{urdf_path, std::move(joint_names), model->getRoot()->name, {}};
  // dyngen's tool is the tip of the chain when no --tip is given: walk to the only leaf.
  urdf::LinkConstSharedPtr link = model->getRoot();
  while (!link->child_links.empty()) {
    if (link->child_links.size() > 1)
      throw std::runtime_error(urdf_path + ": link " + link->name + " branches");
    link = link->child_links.front();
  }
  robot.tip_link = link->name;
  return robot;
}

}  // namespace peers
