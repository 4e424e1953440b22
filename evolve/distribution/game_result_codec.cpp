#include "evolve/distribution/game_result_codec.hpp"

#include <cstring>
#include <type_traits>

namespace testbed::run {

namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull, kFnvPrime = 0x100000001b3ull;

template <class T>
void mix(std::uint64_t& h, const T& value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  for (unsigned char b : bytes) h = (h ^ b) * kFnvPrime;
}

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    for (const T& x : v) put(x);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <class T>
  bool get(T& value) {
    if (in_.size() - at_ < sizeof(T)) return false;
    std::memcpy(&value, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  template <class T>
  bool get_vector(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!get(n) || n > (in_.size() - at_) / sizeof(T)) return false;
    v.resize(n);
    for (T& x : v)
      if (!get(x)) return false;
    return true;
  }
  bool get_string(std::string& s) {
    std::uint64_t n = 0;
    if (!get(n) || n > in_.size() - at_) return false;
    s.assign(in_, at_, n);
    at_ += n;
    return true;
  }
  bool at_end() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace

std::uint64_t batch_fingerprint(const Contestants& who, std::span<const GameJob> jobs) {
  std::uint64_t h = kFnvOffset;
  mix(h, jobs.size());
  for (const GameJob& job : jobs) {
    mix(h, who.id(job.contestant));
    mix(h, job.stream_key);
    mix(h, job.start.size());
    for (double x : job.start) mix(h, x);
  }
  return h;
}

std::string encode_share(std::uint64_t batch, const std::vector<GameResult>& results,
                         std::size_t first, std::size_t stride) {
  Writer w;
  w.put(batch);
  for (std::size_t i = first; i < results.size(); i += stride) {
    const GameResult& r = results[i];
    w.put(r.outcome.reward);
    w.put(r.outcome.decisions);
    w.put(r.outcome.simulated_s);
    w.put(static_cast<std::uint8_t>(r.outcome.success));
    w.put_string(r.outcome.end_cause);
    w.put_vector(r.outcome.terminal_state);
    w.put_vector(r.notes);
    w.put_vector(r.last_observation);
  }
  return w.take();
}

bool decode_share(const std::string& bytes, std::uint64_t batch, std::vector<GameResult>& results,
                  std::size_t first, std::size_t stride) {
  Reader in(bytes);
  std::uint64_t theirs = 0;
  if (!in.get(theirs) || theirs != batch) return false;
  for (std::size_t i = first; i < results.size(); i += stride) {
    GameResult& r = results[i];
    std::uint8_t success = 0;
    if (!in.get(r.outcome.reward) || !in.get(r.outcome.decisions) ||
        !in.get(r.outcome.simulated_s) || !in.get(success) || !in.get_string(r.outcome.end_cause) ||
        !in.get_vector(r.outcome.terminal_state) || !in.get_vector(r.notes) ||
        !in.get_vector(r.last_observation))
      return false;
    r.outcome.success = success != 0;
  }
  return in.at_end();
}

}  // namespace testbed::run
