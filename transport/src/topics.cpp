#include "poinsot/transport/topics.hpp"

namespace poinsot::transport {

std::optional<TopicId> topic_from_string(std::string_view name) noexcept {
  for (const auto& t : kTopicTable) {
    if (t.name == name) return t.id;
  }
  return std::nullopt;
}

}  // namespace poinsot::transport
