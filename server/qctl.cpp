// qctl: asks a running qserver over DDS (topics vbrl/control_request, vbrl/control_change for
// save and load, and vbrl/control_reply, correlated by client_id + request_id). On a secured
// domain it runs as the control role, the only one that may publish saves and loads.
//   qctl status                       counters, curriculum stage, exploration rate
//   qctl policy --state "ball(C,F) goal(C,F,Fo)"   Q values and the greedy action
//   qctl table                        every state's Q values and greedy action (the server's
//                                     rule, server/greedy.h)
//   qctl save [--path NAME]           checkpoint to the server's store (or to a new file NAME
//                                     in the server's control directory, qserver --control-dir)
//   qctl load NAME                    replace the server's table by that of store NAME in the
//                                     server's control directory
// NAME is a plain file name (no directories: A-Z a-z 0-9 . _ -), on the server's host.
// --json prints the reply as one JSON object instead of text.
// qctl first attaches to the server whose status it hears (--server names one when several
// run), asks for its reply in a partition of its own (ControlRequest.reply_partition) and
// takes a reply only from a writer of that server's participant: a reply another peer writes
// is not shown (docs/PROTOCOL.md "Control requests").
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <random>

#include "common/action_space.h"
#include "common/dds.h"
#include "common/state_layout.h"
#include "common/topics.h"
#include "common/dds_identity.h"
#include "common/wire_string.h"
#include "robot_agent/link/server_layout.h"
#include "server/greedy.h"

namespace {

using namespace std::chrono_literals;

struct Reply {
  bool ok = false;
  std::string error;
  std::vector<double> q;
  nlohmann::json json;
};

// qctl's own reply partition: vbrl-qctl-<pid>-<random>, so no other client's replies reach it.
std::string reply_partition() {
  return "vbrl-qctl-" + std::to_string(::getpid()) + "-" + std::to_string(std::random_device{}());
}

// `text` is the REQ_POLICY state label (or index) or the REQ_SAVE / REQ_LOAD path.
// `role`: the server's role whose table policy, table, save and load are about ("": its first).
Reply ask(int domain, const std::string& server_id, std::uint8_t kind, const std::string& text, std::chrono::milliseconds timeout,
          const std::string& role) {
  vbrl::dds::Participant participant(domain);
  const vbrl::dds::ParticipantKey server = vbrl::attach_to_server("auto", server_id, participant, timeout).participant;
  const std::string partition = reply_partition();
  // Reads and state changes go on topics of their own (common/topics.h).
  vbrl::dds::Writer<vbrl_msg_ControlRequest> writer(participant, vbrl::topics::control_topic_for(kind), vbrl::topics::control_qos());
  vbrl::dds::Reader<vbrl_msg_ControlReply> reader(participant, vbrl::topics::kControlReply, vbrl::topics::control_qos(), {},
                                                  partition);
  vbrl::dds::WriterIdentities repliers(reader.get());
  // The server's reply writer in our partition opens with our first request: only the request
  // direction can be matched before it.
  if (!vbrl::dds::wait_for_match(writer, 1, timeout)) {
    throw std::runtime_error("no qserver answered on DDS domain " + std::to_string(domain) + " within " +
                             std::to_string(timeout.count()) + " ms");
  }
  vbrl_msg_ControlRequest req{};
  const std::string client = "qctl-" + std::to_string(::getpid());
  vbrl::to_wire(req.client_id, client);
  req.request_id = std::random_device{}();
  req.kind = kind;
  vbrl::to_wire(req.reply_partition, partition);
  vbrl::to_wire(req.role, role);
  if (kind == vbrl_msg_REQ_POLICY) {
    const bool index = !text.empty() && std::all_of(text.begin(), text.end(), ::isdigit) && text.size() < 9;
    req.state = index ? std::stoi(text) : -1;
    if (!index) vbrl::to_wire(req.state_label, text);  // the server reads it in its own layout
  } else {
    vbrl::to_wire(req.path, text);
  }
  vbrl::dds::WaitSet waitset(participant);
  waitset.attach_reader(reader.get());
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::optional<Reply> reply;
  // Our reader matching the server's writer does not mean the server's writer has matched
  // our reader yet (discovery is not symmetric in time): a reply written before that is
  // lost, so the request is repeated until a reply comes. Every request kind is idempotent.
  auto next_send = std::chrono::steady_clock::now();
  while (!reply && std::chrono::steady_clock::now() < deadline) {
    if (std::chrono::steady_clock::now() >= next_send) {
      writer.write(req);
      next_send += 300ms;
    }
    waitset.wait(50ms);
    reader.take_each_with_info([&](const vbrl_msg_ControlReply* sample, const vbrl_msg_ControlReply&, const dds_sample_info_t& info) {
      if (!sample) return;
      const vbrl_msg_ControlReply& r = *sample;
      if (r.request_id != req.request_id || client != r.client_id) return;
      if (repliers.participant(info.publication_handle) != server) return;  // not written by the server attached to
      Reply out;
      out.ok = r.ok;
      out.error = r.error;
      out.q.assign(r.q._buffer, r.q._buffer + r.q._length);
      out.json = nlohmann::json::parse(r.json ? r.json : "{}", nullptr, false);
      reply = std::move(out);
    });
  }
  if (!reply) throw std::runtime_error("qserver did not reply within " + std::to_string(timeout.count()) + " ms");
  if (!reply->ok) throw std::runtime_error("qserver refused: " + reply->error);
  return *reply;
}

void print_row(const std::string& label, const double* q, int greedy) {
  std::cout << std::left << std::setw(40) << label << std::right << std::fixed << std::setprecision(4);
  for (int a = 0; a < vbrl::kNumActions; ++a) std::cout << ' ' << std::setw(7) << q[a];
  std::cout << "  -> " << vbrl::action_label(greedy) << '\n';
}

void print_header() {
  std::cout << std::left << std::setw(40) << "state" << std::right;
  for (int a = 0; a < vbrl::kNumActions; ++a) std::cout << ' ' << std::setw(7) << vbrl::action_label(a);
  std::cout << "  greedy\n";
}

}  // namespace

int main(int argc, char** argv) {
  int domain = 0;
  bool json = false;
  int timeout_ms = 5000;
  std::string state_label, save_path, load_path, server_id, role;
  CLI::App app{"qctl: ask a running vbrl qserver over DDS"};
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_flag("--json", json, "print the reply as JSON");
  app.add_option("--timeout-ms", timeout_ms, "how long to wait for the server")->check(CLI::PositiveNumber);
  app.add_option("--server", server_id, "the qserver to ask, by the server_id of its status, when several run on the domain");
  app.add_option("--role", role, "the server's role whose table policy, table, save and load are about (default: its first, the shooter)");
  app.require_subcommand(1);
  app.fallthrough();  // --json, --domain, --timeout-ms also after the subcommand
  auto* status = app.add_subcommand("status", "counters, curriculum stage, exploration rate");
  auto* policy = app.add_subcommand("policy", "Q values and greedy action of one state");
  policy->add_option("--state", state_label, "state label in the server's layout, e.g. \"ball(C,F) goal(C,F,Fo)\", or an index")->required();
  auto* table = app.add_subcommand("table", "every state's Q values and greedy action (319 in the paper's layout)");
  auto* save = app.add_subcommand("save", "checkpoint the table and curriculum");
  save->add_option("--path", save_path,
                   "a new file to save into, by plain name (A-Z a-z 0-9 . _ -), created in the server's control directory "
                   "(qserver --control-dir, default: its store's directory); default: the server's own store");
  auto* load = app.add_subcommand("load", "replace the server's table by another store's");
  load->add_option("name", load_path,
                   "the store to read the table from, by plain file name in the server's control directory "
                   "(qserver --control-dir, default: its store's directory)")
      ->required();
  CLI11_PARSE(app, argc, argv);
  const std::chrono::milliseconds timeout(timeout_ms);

  try {
    if (*status) {
      const Reply r = ask(domain, server_id, vbrl_msg_REQ_STATUS, {}, timeout, role);
      std::cout << (json ? r.json.dump() : r.json.dump(2)) << '\n';
    } else if (*policy) {
      const Reply r = ask(domain, server_id, vbrl_msg_REQ_POLICY, state_label, timeout, role);
      if (json) {
        nlohmann::json out = r.json;
        for (int a = 0; a < vbrl::kNumActions; ++a) out["q"][vbrl::action_label(a)] = r.q.at(a);
        std::cout << out.dump() << '\n';
      } else {
        print_header();
        print_row(r.json.at("label").get<std::string>(), r.q.data(), *vbrl::parse_action_label(r.json.at("greedy").get<std::string>()));
      }
    } else if (*table) {
      const Reply r = ask(domain, server_id, vbrl_msg_REQ_TABLE, {}, timeout, role);
      const auto layout = vbrl::StateLayout::from_code(r.json.value("state_layout", 0u));
      if (!layout) throw std::runtime_error("table reply names no known state layout: " + r.json.dump());
      if (r.q.size() != std::size_t(layout->count() * vbrl::kNumActions)) throw std::runtime_error("table reply has the wrong size");
      nlohmann::json out = {{"table_hash", r.json.value("table_hash", 0ull)}, {"layout", layout->name()}, {"states", nlohmann::json::array()}};
      if (!json) print_header();
      for (int s = 0; s < layout->count(); ++s) {
        if (!layout->valid(s)) continue;
        const double* q = &r.q[std::size_t(s) * vbrl::kNumActions];
        if (!json) {
          print_row(layout->label(s), q, vbrl::greedy_action(q, s));
          continue;
        }
        out["states"].push_back({{"state", s}, {"label", layout->label(s)}, {"q", std::vector<double>(q, q + vbrl::kNumActions)},
                                 {"greedy", vbrl::action_label(vbrl::greedy_action(q, s))}});
      }
      if (json) std::cout << out.dump() << '\n';
    } else if (*save) {
      const Reply r = ask(domain, server_id, vbrl_msg_REQ_SAVE, save_path, timeout, role);
      std::cout << (json ? r.json.dump() : "saved to " + r.json.value("saved", std::string())) << '\n';
    } else if (*load) {
      const Reply r = ask(domain, server_id, vbrl_msg_REQ_LOAD, load_path, timeout, role);
      std::cout << (json ? r.json.dump() : "loaded " + load_path) << '\n';
    }
  } catch (const std::exception& e) {
    std::cerr << "qctl: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
