#pragma once
// The QoS ROS 2 nodes use by default, for the bridge and for the tests' peer, which must match it.
#include <dds/dds.h>

namespace neuroloop::ros2 {

/// rmw_qos_profile_default: reliable, volatile, keep last `depth`. The caller deletes it.
inline dds_qos_t* ros_default_qos(int32_t depth) {
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
    return q;
}

}  // namespace neuroloop::ros2
