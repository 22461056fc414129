#include "intervote/experiment/runner.hpp"

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

namespace intervote::experiment {

namespace {

std::string describe(const Task& task) {
  char rate[32];
  const auto end = std::to_chars(rate, rate + sizeof rate, task.rate).ptr;
  return "method " + task.method + ", rate " + std::string(rate, end) + ", run " +
         std::to_string(task.run) + " (seed " + std::to_string(task.seed) + ")";
}

std::string message_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

struct Finished {
  const Task* task;
  sim::RunResult result;
  Trace trace;
};

// The hand-over from the workers to the writer.
class Channel {
 public:
  void push(Finished f) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(f));
    }
    ready_.notify_one();
  }
  void worker_done() {
    {
      std::lock_guard lock(mutex_);
      ++workers_done_;
    }
    ready_.notify_one();
  }
  // The next result, or none when every worker has finished and the queue is empty.
  std::optional<Finished> pop(std::size_t workers) {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || workers_done_ == workers; });
    if (queue_.empty()) return std::nullopt;
    Finished f = std::move(queue_.front());
    queue_.pop_front();
    return f;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Finished> queue_;
  std::size_t workers_done_ = 0;
};

void check_result(const Task& task, const sim::RunResult& r) {
  if (r.method != task.method || r.rate != task.rate || r.run != task.run || r.seed != task.seed ||
      r.world_seed != task.world_seed)
    throw Error("the episode for " + describe(task) + " returned the result of another run (" +
                "method " + r.method + ", run " + std::to_string(r.run) + ", seed " +
                std::to_string(r.seed) + ")");
}

}  // namespace

EpisodeError::EpisodeError(const Task& task, std::exception_ptr cause, const std::string& what)
    : Error(what), task_(task), cause_(std::move(cause)) {}

RunReport run_experiment(Store& store, std::int64_t experiment, const std::vector<Task>& plan,
                         const Episode& episode, const RunnerOptions& options) {
  if (options.jobs == 0) throw InputError("jobs", "must be at least 1");
  const auto start = std::chrono::steady_clock::now();
  RunReport report;
  report.planned = plan.size();

  const std::set<RunKey> stored = store.stored_runs(experiment);
  std::vector<const Task*> pending;
  for (const Task& t : plan)
    if (!stored.contains({t.method, t.rate, t.run})) pending.push_back(&t);
  report.already_stored = plan.size() - pending.size();

  std::ostream& stream = options.progress ? *options.progress : std::cerr;
  if (report.already_stored > 0 && options.progress_style != ProgressStyle::none)
    stream << "resuming: " << report.already_stored << " of " << plan.size()
           << " runs already stored\n";
  Progress progress(stream, pending.size(), options.progress_style);

  Channel channel;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  const Task* failed_task = nullptr;
  std::exception_ptr failure;

  const std::size_t workers = std::min(options.jobs, std::max<std::size_t>(pending.size(), 1));
  std::exception_ptr write_failure;
  {
    std::vector<std::jthread> threads;
    threads.reserve(workers);
    for (std::size_t w = 0; w < workers; ++w)
      threads.emplace_back([&] {
        while (!stop.load()) {
          const std::size_t i = next.fetch_add(1);
          if (i >= pending.size()) break;
          const Task& task = *pending[i];
          try {
            Trace trace;
            sim::RunResult r = episode(task, options.trace ? &trace : nullptr);
            channel.push({&task, std::move(r), std::move(trace)});
          } catch (...) {
            std::lock_guard lock(failure_mutex);
            if (!failure) {
              failure = std::current_exception();
              failed_task = &task;
            }
            stop.store(true);
            break;
          }
        }
        channel.worker_done();
      });

    // The writer: every finished run is written, even after a failure elsewhere.
    while (std::optional<Finished> f = channel.pop(workers)) {
      if (write_failure) continue;  // drain, so the workers can finish
      try {
        check_result(*f->task, f->result);
        const WriteOutcome w =
            store.write_run(experiment, f->result, options.trace ? &f->trace : nullptr);
        ++(w == WriteOutcome::written ? report.computed : report.already_stored);
        progress.advance();
      } catch (...) {
        write_failure = std::current_exception();
        stop.store(true);
      }
    }
  }  // joins the workers
  progress.finish();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (write_failure) std::rethrow_exception(write_failure);
  if (failure)
    throw EpisodeError(*failed_task, failure,
                       "the episode failed for " + describe(*failed_task) + ": " +
                           message_of(failure) + " (the " + std::to_string(report.computed) +
                           " runs finished before it are stored; run again to resume)");
  return report;
}

}  // namespace intervote::experiment
