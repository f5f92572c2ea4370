// parse_and_check: the parser and the domain check side by side on two threads.
//
// In the usual section order every declaration comes before the first action, so when the
// parser announces that action, what the check needs of the declarations is final. A second
// thread then builds the tables and checks each action as the parser delivers it, while the
// parser goes on reading. A declaration section after an action ends that: the thread is
// stopped, its findings are dropped, and the domain is checked after parsing as usual.
//
// The findings are the same, in the same order, as parse_file followed by check_domain:
// each part of the check reports into its own engine, and the engines are appended in the
// order the one-thread check reports them (tables, duplicate actions, checks).

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

#include "checker.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/sema/domain_model.hpp"
#include "mdesc/syntax/parser.hpp"

namespace mdesc::sema {
namespace {

bool is_action_section(std::string_view keyword) {
  return keyword == ":action" || keyword == ":durative-action";
}

// The sections the tables and check_declarations read.
bool is_declaration_section(std::string_view keyword) {
  return keyword == ":requirements" || keyword == ":types" || keyword == ":constants" ||
         keyword == ":predicates" || keyword == ":functions" || keyword == ":attributes" ||
         keyword == ":derived" || keyword == ":axiom";
}

class ParallelCheck final : public syntax::DomainObserver {
 public:
  ParallelCheck(const source::SourceManager& sm, const diag::DiagOptions& diag_options,
                const CheckOptions& options)
      : sm_(sm),
        diag_options_(diag_options),
        options_(options),
        tables_diags_(diag_options),
        check_diags_(diag_options) {}
  ParallelCheck(const ParallelCheck&) = delete;
  ParallelCheck& operator=(const ParallelCheck&) = delete;
  ~ParallelCheck() override { abandon(); }

  void section_starts(const syntax::Domain& domain, std::string_view keyword) override {
    if (is_action_section(keyword)) {
      if (!checking_ && !abandoned_) start_checking(domain);
    } else if (checking_ && is_declaration_section(keyword)) {
      abandon();  // before the parser writes the section the thread is reading
    }
  }

  void action_parsed(const syntax::Domain& domain) override {
    if (!checking_ || abandoned_) return;
    // A copy: the parser's vector of actions may reallocate. Its nodes are in the arena.
    batch_.push_back(domain.actions.back());
    if (batch_.size() >= kBatch) publish();
  }

  void parsing_ends(const syntax::Domain* kept) override {
    if (!kept) abandon();  // the domain is about to be destroyed
  }

  /// After parsing: the model the check resolved when it ran beside the parser (its findings
  /// are then in `diags`); null when the caller still has to check the domain.
  std::unique_ptr<const DomainModel> finish(diag::DiagnosticEngine& diags) {
    if (!checking_ || abandoned_) {
      abandon();
      return nullptr;
    }
    publish();
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    wake_.notify_one();
    worker_.join();
    if (error_) std::rethrow_exception(error_);
    diag::DiagnosticEngine action_diags(diag_options_);
    tables_->index_actions(&action_diags);
    checker_->finish_domain();
    diags.absorb(std::move(tables_diags_));
    diags.absorb(std::move(action_diags));
    diags.absorb(std::move(check_diags_));
    checker_.reset();  // it views the model, which moves out
    return std::make_unique<const DomainModel>(std::move(*tables_));
  }

 private:
  // Actions are handed over in batches: one lock and wake-up per batch, not per action.
  static constexpr std::size_t kBatch = 64;

  void start_checking(const syntax::Domain& domain) {
    try {
      worker_ = std::thread([this, &domain] { run(domain); });
      checking_ = true;
    } catch (const std::system_error&) {
      abandoned_ = true;  // no thread to be had: the domain is checked after parsing
    }
  }

  void publish() {
    if (batch_.empty()) return;
    {
      std::lock_guard lock(mutex_);
      queue_.insert(queue_.end(), batch_.begin(), batch_.end());
    }
    batch_.clear();
    wake_.notify_one();
  }

  void abandon() {
    {
      std::lock_guard lock(mutex_);
      abandoned_ = true;
    }
    wake_.notify_one();
    if (worker_.joinable()) worker_.join();
  }

  void run(const syntax::Domain& domain) {
    try {
      tables_.emplace(DomainModel::build_declarations(domain, &tables_diags_));
      checker_.emplace(sm_, *tables_, check_diags_, options_);
      checker_->check_declarations();
      std::vector<syntax::Action> taken;
      for (;;) {
        {
          std::unique_lock lock(mutex_);
          wake_.wait(lock, [&] { return !queue_.empty() || closed_ || abandoned_; });
          if (abandoned_ || (queue_.empty() && closed_)) return;
          taken.swap(queue_);
        }
        // Each action is resolved for the model here too, in order (the checker does not
        // read what that adds), so that finish() has only the action index left to build.
        for (const syntax::Action& action : taken) {
          checker_->check_action(action);
          tables_->resolve_action(action);
        }
        taken.clear();
      }
    } catch (...) {
      error_ = std::current_exception();
    }
  }

  const source::SourceManager& sm_;
  const diag::DiagOptions& diag_options_;
  const CheckOptions& options_;

  bool checking_ = false;              // parser thread only: the first action has come
  std::vector<syntax::Action> batch_;  // parser thread only: parsed, not yet published

  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<syntax::Action> queue_;  // published, not yet taken (under mutex_)
  bool closed_ = false;                // every action is published (under mutex_)
  bool abandoned_ = false;             // under mutex_; read unlocked only by the parser
  std::thread worker_;

  // The worker's, until it is joined.
  diag::DiagnosticEngine tables_diags_, check_diags_;
  std::optional<DomainModel> tables_;
  std::optional<Checker> checker_;
  std::exception_ptr error_;
};

}  // namespace

CheckedFile parse_and_check_model(const source::SourceManager& sm, source::FileId file,
                                  diag::DiagnosticEngine& diags, const CheckOptions& options,
                                  bool* checked_beside) {
  if (checked_beside) *checked_beside = false;
  const bool parallel = sm.text(file).size() >= options.parallel_from_bytes &&
                        diags.options().error_limit == 0 && std::thread::hardware_concurrency() > 1;
  CheckedFile out;
  if (!parallel) {
    out.parsed = syntax::parse_file(sm, file, diags);
  } else {
    ParallelCheck beside(sm, diags.options(), options);
    out.parsed = syntax::parse_file(sm, file, diags, &beside);
    if (out.parsed.domain) out.model = beside.finish(diags);
    if (checked_beside) *checked_beside = out.model != nullptr;
    if (out.model) return out;
  }
  if (out.parsed.domain && !diags.should_stop())
    out.model = std::make_unique<const DomainModel>(
        check_domain_model(sm, *out.parsed.domain, diags, options));
  return out;
}

syntax::ParsedFile parse_and_check(const source::SourceManager& sm, source::FileId file,
                                   diag::DiagnosticEngine& diags, const CheckOptions& options,
                                   bool* checked_beside) {
  return std::move(parse_and_check_model(sm, file, diags, options, checked_beside).parsed);
}

}  // namespace mdesc::sema
