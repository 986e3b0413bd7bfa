// The bag's index through the rosbag C++ API: topics, counts and time span without
// reading a message. The Bag is closed again at once (its index holds an entry per
// message, so keeping it open would grow with the bag).
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "bag_source.hpp"

namespace lvdot::ros1::detail {

BagSummary readIndex(const std::string& path) {
  BagSummary summary;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      if (summary.md5.count(c->topic)) continue;
      summary.md5[c->topic] = c->md5sum;
      rosbag::View view(bag, rosbag::TopicQuery(c->topic));
      summary.topics.push_back({c->topic, c->datatype, view.size()});
    }
    if (all.size() > 0) {
      summary.begin = toSeconds(all.getBeginTime());
      summary.end = toSeconds(all.getEndTime());
    }
  } catch (const std::exception& e) {  // rosbag's exceptions, the odd bad_alloc
    throw BagError("bag '" + path + "': " + e.what());
  }
  return summary;
}

}  // namespace lvdot::ros1::detail
