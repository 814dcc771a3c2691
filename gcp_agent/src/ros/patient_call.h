// Service calls that cannot hang and that wait for a node that is down: roscpp's ServiceClient::call has no timeout
// (a stopped node holds it forever), and a persistent client stays broken after its server restarts.
#pragma once
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <future>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "gcp_core/train/step_source.h"

namespace gcp::agent {

/// How long to wait, and how often to say so.
struct Patience {
  double call_s = 60;     ///< one call's answer
  double state_s = 10;    ///< sim_node's state after an action (lock-step)
  double total_s = 600;   ///< the server's absence altogether, then the caller gives up with an error
  double warn_every_s = 10;
  /// Set (to a signal's number) when the node is asked to stop: waits for an absent node end then (callPatiently
  /// with core::SourceLost, RosSim's state after stop_grace_s), so that the run stops while it can still save.
  std::atomic<int>* stop = nullptr;
  double stop_grace_s = 1;
  int stopping() const { return stop != nullptr ? stop->load() : 0; }
  /// ROS shuts down (rosnode kill, a second signal): a stop too, as SIGTERM is, where there is a stop to ask for
  /// (false: none, the caller fails as before).
  bool shutdownIsAStop() const {
    if (stop == nullptr) return false;
    int none = 0;
    stop->compare_exchange_strong(none, SIGTERM);
    return true;
  }
};

/// One call of `client`, given up on after `seconds` (the thread making it is left to finish or fail on its own;
/// the caller then uses a new client). False when the call failed or timed out.
template <class Srv>
bool callWithin(const ros::ServiceClient& client, Srv& srv, double seconds) {
  auto answer = std::make_shared<std::promise<std::pair<bool, typename Srv::Response>>>();
  std::future<std::pair<bool, typename Srv::Response>> f = answer->get_future();
  std::thread([c = ros::ServiceClient(client), request = srv.request, answer]() mutable {
    Srv s;
    s.request = request;
    const bool ok = c.call(s);
    answer->set_value({ok, s.response});
  }).detach();
  if (f.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready) return false;
  auto [ok, response] = f.get();
  srv.response = std::move(response);
  return ok;
}

/// Call the service `name` through `client` until it answers: where the call fails or times out, a new persistent
/// client waits for the service to come back, with a warning (what it waits for, for how long) every
/// warn_every_s. Throws std::runtime_error after total_s without an answer, or at shutdown; core::SourceLost where
/// a call fails once a stop is asked for (p.stop).
template <class Srv>
void callPatiently(ros::ServiceClient& client, Srv& srv, const std::string& name, const std::string& who, const Patience& p) {
  const ros::WallTime start = ros::WallTime::now();
  ros::WallTime warned = start;
  while (ros::ok()) {
    if (client.isValid() && callWithin(client, srv, p.call_s)) return;
    if (p.stopping() != 0)
      throw core::SourceLost(who + "'s service " + name + " did not answer after the stop (signal " +
                             std::to_string(p.stopping()) + ")");
    const double waited = (ros::WallTime::now() - start).toSec();
    if (waited > p.total_s)
      throw std::runtime_error(who + "'s service " + name + " has not answered for " + std::to_string(static_cast<int>(waited)) +
                               " s; is it running?");
    if ((ros::WallTime::now() - warned).toSec() >= p.warn_every_s) {
      ROS_WARN("agent_node: waiting for %s's service %s (%.0f s so far; giving up after %.0f s)", who.c_str(), name.c_str(), waited,
               p.total_s);
      warned = ros::WallTime::now();
    }
    ros::NodeHandle nh;
    client = nh.serviceClient<Srv>(name, true);
    client.waitForExistence(ros::Duration(1.0));
  }
  if (p.shutdownIsAStop())
    throw core::SourceLost("shutting down (signal " + std::to_string(p.stopping()) + ") while waiting for " + who +
                           "'s service " + name);
  throw std::runtime_error("shutting down while waiting for " + who + "'s service " + name);
}

}  // namespace gcp::agent
