// Cross-process tests of tvmpc_probe: a child probe publishes a sample with every field set to
// a distinct value and this process reads it intact (every field compared), the reverse
// direction through the probe's JSON output, timeouts, and liveliness loss when a publishing
// process is killed. Every child is killed and reaped on exit, also on failure.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/dds.hpp"
#include "common/dds/domain_id.hpp"
#include "common/dds/json_codec.hpp"
#include "common/dds/message_fields.hpp"
#include "common/dds/topic_dispatch.hpp"

extern char** environ;

namespace tvmpc::probe {
namespace {

using namespace std::chrono_literals;

const char* const kProbe = TVMPC_BINARY_DIR "/services/probe/tvmpc_probe";

uint32_t UniqueDomain() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return dds::UniqueDomainId(std::string(info->test_suite_name()) + "." + info->name());
}

// A child process with stdout/stderr captured; killed and reaped by the destructor.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    int out_pipe[2];
    int err_pipe[2];
    if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
    posix_spawn_file_actions_addclose(&actions, err_pipe[0]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(out_pipe[1]);
    close(err_pipe[1]);
    out_fd_ = out_pipe[0];
    err_fd_ = err_pipe[0];
    if (rc != 0) {
      pid_ = -1;
      throw std::runtime_error(std::string("posix_spawn ") + args[0] + " failed");
    }
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(out_fd_);
    close(err_fd_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Waits up to timeout for exit; returns the exit code, or -1 on timeout / abnormal end.
  // Collects the output meanwhile.
  int Wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      Drain(20);
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        Drain(0);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
    }
    return -1;
  }
  void Kill() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
  }
  const std::string& out() const { return out_; }
  const std::string& err() const { return err_; }

 private:
  void Drain(int timeout_ms) {
    pollfd fds[2] = {{out_fd_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
    if (poll(fds, 2, timeout_ms) <= 0) return;
    char buffer[65536];
    for (int i = 0; i < 2; ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
      const ssize_t n = read(fds[i].fd, buffer, sizeof(buffer));
      if (n > 0) (i == 0 ? out_ : err_).append(buffer, static_cast<size_t>(n));
    }
  }

  pid_t pid_ = -1;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::string out_;
  std::string err_;
};

class ProbeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("CYCLONEDDS_URI", "file://" TVMPC_SOURCE_DIR "/configs/dds/loopback.xml", 1);
  }
  ProbeTest() : domain_(UniqueDomain()), participant_(domain_) {}
  std::vector<std::string> ProbeArgs(std::vector<std::string> extra) const {
    std::vector<std::string> args{kProbe, "--domain", std::to_string(domain_), "--robot", "probe_test"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  uint32_t domain_;
  dds::Participant participant_;
};

template <typename M>
void ExpectSameFields(const M& expected, const M& actual, const char* topic) {
  const auto a = msg::FlattenFields(expected);
  const auto b = msg::FlattenFields(actual);
  ASSERT_EQ(a.size(), b.size());
  size_t mismatches = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) {
      if (++mismatches <= 5) ADD_FAILURE() << topic << " " << a[i].first << ": sent " << a[i].second << ", got " << b[i].second;
    }
  }
  EXPECT_EQ(mismatches, 0u) << topic;
}

// A child probe publishes every topic type with all fields distinct; this process reads each
// sample through the typed reader and compares every field.
TEST_F(ProbeTest, ChildPublishesEveryFieldIntact) {
  unsigned seed = 11;
  for (const char* topic_suffix : msg::kAllTopics) {
    msg::DispatchTopic(topic_suffix, [&](auto tag) {
      using T = typename decltype(tag)::type;
      T sent{};
      msg::FillDistinct(&sent, seed += 1000);
      dds::Topic<T> topic(participant_, msg::TopicName("probe_test", topic_suffix));
      dds::QosSettings qos = dds::TopicQos(topic_suffix, true, false);
      dds::Reader<T> reader(participant_, topic, qos);
      Child child(ProbeArgs({"--publish", topic_suffix, "--json", msg::ToJsonLine(sent), "--timeout", "10"}));
      ASSERT_TRUE(reader.WaitForData(DDS_SECS(10))) << topic_suffix << ": " << child.err();
      T received{};
      ASSERT_TRUE(reader.TakeLatest(&received));
      ExpectSameFields(sent, received, topic_suffix);
      EXPECT_EQ(child.Wait(10s), 0) << topic_suffix << ": " << child.err();
    });
  }
}

// The reverse direction: this process writes, a child probe prints the sample as JSON.
TEST_F(ProbeTest, ChildPrintsEveryFieldAsJson) {
  for (const char* topic_suffix : {msg::topic::kMpcPlan, msg::topic::kDiagnostics, msg::topic::kTerrain}) {
    msg::DispatchTopic(topic_suffix, [&](auto tag) {
      using T = typename decltype(tag)::type;
      T sent{};
      msg::FillDistinct(&sent, 5);
      dds::Topic<T> topic(participant_, msg::TopicName("probe_test", topic_suffix));
      dds::Writer<T> writer(participant_, topic, dds::TopicQos(topic_suffix, true, true));
      // --lockstep: a reliable subscription, so that samples written before the child has
      // matched the writer (discovery is asymmetric) are still delivered.
      Child child(ProbeArgs({"--topic", topic_suffix, "--count", "2", "--timeout", "10", "--lockstep", "--json"}));
      ASSERT_TRUE(writer.WaitForReaders(1, DDS_SECS(10))) << child.err();
      ASSERT_TRUE(writer.Write(sent));
      // terrain is keep-last 1: the second write could replace the first before delivery.
      ASSERT_TRUE(writer.WaitForAcks(DDS_SECS(10)));
      ASSERT_TRUE(writer.Write(sent));
      ASSERT_EQ(child.Wait(10s), 0) << topic_suffix << " out=" << child.out().size() << " bytes, err: " << child.err();
      const size_t newline = child.out().find('\n');
      ASSERT_NE(newline, std::string::npos);
      EXPECT_EQ(std::count(child.out().begin(), child.out().end(), '\n'), 2);
      T printed{};
      msg::FromJsonText(child.out().substr(0, newline), &printed);
      ExpectSameFields(sent, printed, topic_suffix);
    });
  }
}

TEST_F(ProbeTest, TimeoutsExitOneWithMessage) {
  Child subscriber(ProbeArgs({"--topic", "low_state", "--timeout", "0.3"}));
  Child publisher(ProbeArgs({"--publish", "estop", "--timeout", "0.3"}));
  EXPECT_EQ(subscriber.Wait(10s), 1);
  EXPECT_NE(subscriber.err().find("timeout: no sample on rt/probe_test/low_state"), std::string::npos)
      << subscriber.err();
  EXPECT_EQ(publisher.Wait(10s), 1);
  EXPECT_NE(publisher.err().find("readers matched"), std::string::npos) << publisher.err();
}

TEST_F(ProbeTest, BadInputExitsTwoWithOneLine) {
  Child unknown(ProbeArgs({"--topic", "low_stat"}));
  Child bad_json(ProbeArgs({"--publish", "low_cmd", "--json", R"({"motors": 3})"}));
  Child bad_flag(ProbeArgs({"--topic", "low_state", "--count", "-4"}));
  EXPECT_EQ(unknown.Wait(10s), 2);
  EXPECT_NE(unknown.err().find("unknown topic 'low_stat'"), std::string::npos) << unknown.err();
  EXPECT_EQ(bad_json.Wait(10s), 2);
  EXPECT_NE(bad_json.err().find("motors: expected an array of 12 elements"), std::string::npos)
      << bad_json.err();
  EXPECT_EQ(bad_flag.Wait(10s), 2);
  EXPECT_EQ(std::count(bad_flag.err().begin(), bad_flag.err().end(), '\n'), 1) << bad_flag.err();
}

// A publishing process that is killed stops being alive for the reader within about the
// default writer lease (1 s), while a clean exit is seen as an unmatched writer.
TEST_F(ProbeTest, KilledPublisherLosesLiveliness) {
  dds::Topic<msg::BodyState> topic(participant_, msg::TopicName("probe_test", "body_state"));
  dds::Reader<msg::BodyState> reader(participant_, topic, dds::TopicQos("body_state", false, false));
  Child child(ProbeArgs({"--publish", "body_state", "--repeat", "1000", "--rate", "50",
                         "--json", R"({"tick": 42})"}));
  ASSERT_TRUE(reader.WaitForData(DDS_SECS(10))) << child.err();
  EXPECT_EQ(reader.publisher_alive_count(), 1);
  child.Kill();
  const auto killed = std::chrono::steady_clock::now();
  while (reader.publisher_alive_count() > 0 && std::chrono::steady_clock::now() - killed < 5s) {
    std::this_thread::sleep_for(10ms);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_EQ(reader.publisher_alive_count(), 0);
  EXPECT_EQ(reader.publisher_not_alive_count(), 1);
  EXPECT_LT(seconds, 2.5);
  RecordProperty("liveliness_lost_after_s", std::to_string(seconds));
  std::printf("killed publisher seen not alive after %.3f s\n", seconds);
}

}  // namespace
}  // namespace tvmpc::probe
