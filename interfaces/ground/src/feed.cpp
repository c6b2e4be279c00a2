#include "acs/ground/feed.hpp"

#include <algorithm>

namespace acs::ground {

using nlohmann::json;

Feed::Feed(const Dictionary& dictionary, const FeedOptions& options, McapWriter* recorder)
    : options_(options), recorder_(recorder), annotator_(dictionary) {
  if (recorder_ != nullptr) {
    for (const Topic& t : kGroundTopics) {
      const std::uint16_t schema = recorder_->addSchema(t.type, jsonSchema(t.id));
      channels_[static_cast<std::size_t>(t.id)] = recorder_->addChannel(schema, topicName(t.id));
    }
  }
}

void Feed::accept(TopicId topic, json message, std::uint64_t receive_ns, std::uint64_t source_ns) {
  const std::size_t index = static_cast<std::size_t>(topic);
  const double t_ms = static_cast<double>(receive_ns) * 1e-6;
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_[index];
  if (recorder_ != nullptr) {
    recorder_->write(channels_[index], receive_ns, source_ns, message.dump());
  }
  annotator_.annotate(topic, message);
  if (!acs::bus::topic(topic).streamed) {
    return;
  }
  const json m = {{"topic", topicName(topic)},
                  {"t", t_ms},
                  {"src_t", source_ns != 0 ? json(static_cast<double>(source_ns) * 1e-6) : json()},
                  {"data", message}};
  pending_.push_back(Entry{topic, t_ms, std::make_shared<const std::string>(m.dump())});
}

void Feed::noteCommand(const CommandIn& command) {
  std::lock_guard<std::mutex> lock(mutex_);
  annotator_.noteCommand(command);
}

std::string batchText(const std::vector<Batch>& messages, bool history) {
  std::size_t size = 64;
  for (const Batch& m : messages) {
    size += m->size() + 1;
  }
  std::string text;
  text.reserve(size);
  text += history ? R"({"type":"batch","history":true,"messages":[)"
                  : R"({"type":"batch","history":false,"messages":[)";
  for (std::size_t i = 0; i < messages.size(); ++i) {
    text += i == 0 ? "" : ",";
    text += *messages[i];
  }
  text += "]}";
  return text;
}

Batch Feed::takeBatch() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_.empty()) {
    return nullptr;
  }
  std::vector<Batch> texts;
  texts.reserve(pending_.size());
  for (Entry& entry : pending_) {
    texts.push_back(entry.text);
    switch (entry.topic) {
      case TopicId::Event:
        events_.push_back(std::move(entry));
        break;
      case TopicId::CommandResponse:
        responses_.push_back(std::move(entry));
        break;
      case TopicId::Target:
        target_.clear();  // the newest only
        target_.push_back(std::move(entry));
        break;
      default:
        timed_bytes_ += entry.text->size();
        timed_.push_back(std::move(entry));
        break;
    }
  }
  pending_.clear();
  prune();
  return std::make_shared<const std::string>(batchText(texts, false));
}

void Feed::prune() {
  const double newest = timed_.empty() ? 0.0 : timed_.back().t_ms;
  while (!timed_.empty() && (timed_.front().t_ms < newest - options_.history_s * 1e3 ||
                             timed_bytes_ > options_.history_bytes)) {
    timed_bytes_ -= timed_.front().text->size();
    timed_.pop_front();
  }
  while (events_.size() > options_.kept_events) {
    events_.pop_front();
  }
  while (responses_.size() > options_.kept_responses) {
    responses_.pop_front();
  }
}

std::vector<Batch> Feed::history() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<const Entry*> all;
  for (const std::deque<Entry>* d : {&target_, &events_, &responses_, &timed_}) {
    for (const Entry& e : *d) {
      all.push_back(&e);
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Entry* a, const Entry* b) { return a->t_ms < b->t_ms; });
  std::vector<Batch> batches;
  std::vector<Batch> chunk;
  for (std::size_t i = 0; i < all.size(); ++i) {
    chunk.push_back(all[i]->text);
    if (chunk.size() == options_.history_batch_messages || i + 1 == all.size()) {
      batches.push_back(std::make_shared<const std::string>(batchText(chunk, true)));
      chunk.clear();
    }
  }
  return batches;
}

const std::deque<Feed::Entry>& Feed::keptOf(TopicId topic) const {
  switch (topic) {
    case TopicId::Event:
      return events_;
    case TopicId::CommandResponse:
      return responses_;
    case TopicId::Target:
      return target_;
    default:
      return timed_;
  }
}

HistoryAnswer Feed::query(const HistoryQuery& q) const {
  std::lock_guard<std::mutex> lock(mutex_);
  HistoryAnswer a;
  const std::deque<Entry>& kept = keptOf(q.topic);
  // Newest first, so that the limit keeps the newest; the answer is then put oldest first.
  for (auto e = kept.rbegin(); e != kept.rend(); ++e) {
    if (e->topic != q.topic) {
      continue;
    }
    a.oldest_ms = std::min(a.oldest_ms.value_or(e->t_ms), e->t_ms);
    a.newest_ms = std::max(a.newest_ms.value_or(e->t_ms), e->t_ms);
    if (e->t_ms < q.start_ms || e->t_ms > q.end_ms) {
      continue;
    }
    if (a.messages.size() == q.limit) {
      a.truncated = true;
    } else {
      a.messages.push_back(e->text);
    }
  }
  std::reverse(a.messages.begin(), a.messages.end());
  return a;
}

std::array<std::uint64_t, kTopicCount> Feed::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

void Feed::flushRecorder() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (recorder_ != nullptr) {
    recorder_->flush();
  }
}

}  // namespace acs::ground
