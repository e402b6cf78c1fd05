#include "connections.h"

#include <ros/master.h>
#include <xmlrpcpp/XmlRpcException.h>

#include <string>

namespace rrt_replanner {
namespace {

// Subscribers of `topic` in the master's system state ([publishers, subscribers, services], each a
// list of [topic, [node, ...]]).
int listedSubscribers(XmlRpc::XmlRpcValue& state, const std::string& topic) {
  XmlRpc::XmlRpcValue& subscribers = state[1];
  for (int i = 0; i < subscribers.size(); ++i) {
    if (static_cast<std::string>(subscribers[i][0]) == topic) return subscribers[i][1].size();
  }
  return 0;
}

}  // namespace

bool subscribersConnected(const std::vector<const ros::Publisher*>& publishers) {
  XmlRpc::XmlRpcValue request, response, state;
  request[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", request, response, state, false)) return false;
  try {
    for (const ros::Publisher* publisher : publishers) {
      const int listed = listedSubscribers(state, publisher->getTopic());
      if (static_cast<int>(publisher->getNumSubscribers()) < listed) return false;
    }
  } catch (const XmlRpc::XmlRpcException&) {
    return false;  // a malformed answer: not known to be connected
  }
  return true;
}

}  // namespace rrt_replanner
