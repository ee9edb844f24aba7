// SPDX-License-Identifier: GPL-3.0-or-later
// Training speed inside the app against headless training on the same settings, the rate of
// snapshots and redraws, and the longest stall of the GUI event loop while training.
//
//   oceanrl_app_throughput [--episodes N] [--max-steps N] [--rounds N] [--app-only 1]
//                          [--probe-ms N]
//
// Then, with the run's greedy path on the map, --hours N steps of the time slider (default 13):
// each one's time from the step to the window repainted and to the new time-optimal plan
// shown, and its GUI CPU; and the longest event-loop gap while a study (the bundled Fig. 7
// study, --study-episodes per run, default 300) makes progress for --study-seconds (default
// 8). Both are timed twice: with the tables as they are, and with their columns resized to
// their contents on every update (the app before 2026-12, "old").
//
// --app-only 1 leaves out the headless and worker-alone runs (to profile the app alone).
// The GUI thread's CPU includes the stall probe's own ticks (every --probe-ms, default 5; 0 =
// no probe and no gap figure); the same probe on the idle window is measured first and
// printed beside it.
//
// Runs offscreen unless QT_QPA_PLATFORM is set. Prints one line per figure.
#include <time.h>

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QHeaderView>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "ExperimentsPanel.h"
#include "MainWindow.h"
#include "MapView.h"
#include "MissionActions.h"
#include "MissionPanel.h"
#include "TrainingPanel.h"
#include "TrainingPlots.h"
#include "TrainingWorker.h"

using namespace oceanrl;

static double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

// Runs the event loop as the app does (blocking in poll while nothing happens) until `done`
// or `ms` have passed. (processEvents(WaitForMoreEvents, ms) never blocks: it spins.)
static void runLoopFor(int ms, const std::function<bool()>& done = {}) {
  QEventLoop loop;
  QTimer check;
  QObject::connect(&check, &QTimer::timeout, &loop, [&] {
    if (done && done()) loop.quit();
  });
  check.start(20);
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  if (!done || !done()) loop.exec();
}

// "median [lowest - highest]" of `values` times `scale`, each printed with `format`.
static std::string spread(std::vector<double> values, double scale = 1.0,
                          const char* format = "%.0f") {
  if (values.empty()) return "n/a";
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  auto text = [format, scale](double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v * scale);
    return std::string(buffer);
  };
  return text(median) + " [" + text(values.front()) + " - " + text(values.back()) + "]";
}

// Handles what is posted until `done` (or 10 s), without waiting in poll.
static void drain(const std::function<bool()>& done = [] { return true; }) {
  QElapsedTimer t;
  t.start();
  do {
    for (int k = 0; k < 3; ++k) QApplication::processEvents();
    if (done()) return;
    QThread::usleep(200);
  } while (t.elapsed() < 10000);
}

// The ETA table as before: every column resized to its contents on each update, its items made
// anew on each refresh.
static void oldEtaTable(QTableWidget* eta) {
  eta->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  eta->clearContents();
}

// `steps` steps of the time slider: for each, ms to the repaint and ms to the new plan shown.
static void timeHours(ui::MainWindow& window, int steps, bool old) {
  QTableWidget* eta = window.missions()->panel()->etaTable();
  const QHeaderView::ResizeMode mode = eta->horizontalHeader()->sectionResizeMode(0);
  std::vector<double> repaint, planned, cpu;
  const int hours = window.timeSlider()->maximum() + 1;
  int rows = 0;
  for (int k = 0; k < steps; ++k) {
    if (old) oldEtaTable(eta);
    const int next = (window.timeSlider()->value() + 1) % hours;
    QElapsedTimer t;
    t.start();
    const double cpu0 = threadCpuSeconds();
    window.setTimeIndex(next);
    drain();
    repaint.push_back(t.nsecsElapsed() / 1e6);
    drain([&] { return !window.baselinePending(); });
    planned.push_back(t.nsecsElapsed() / 1e6);
    cpu.push_back((threadCpuSeconds() - cpu0) * 1e3);
    rows = std::min(rows == 0 ? eta->rowCount() : rows, eta->rowCount());
  }
  eta->horizontalHeader()->setSectionResizeMode(mode);
  std::printf(
      "hour change (%s):   %s ms to the repaint, %s ms to the plan shown, GUI CPU %s ms "
      "(%d steps, ETA table >= %d rows%s)\n",
      old ? "old" : "now", spread(repaint, 1.0, "%.1f").c_str(),
      spread(planned, 1.0, "%.1f").c_str(), spread(cpu, 1.0, "%.1f").c_str(), steps, rows,
      window.lastGreedy() ? ", greedy path on the map" : ", NO greedy path");
}

// The longest event-loop gap while the bundled Fig. 7 study makes progress for `seconds`.
static void timeStudy(ui::MainWindow& window, int episodes, int seconds, bool old) {
  ui::ExperimentsPanel* panel = window.experiments();
  if (auto* dock = window.findChild<QDockWidget*>("experimentsDock")) dock->raise();
  QTemporaryDir dir;
  panel->setOutputFolder(dir.path());
  panel->setEpisodesOverride(episodes);
  panel->setThreads(1);
  QHeaderView* header = panel->table()->horizontalHeader();
  std::vector<QHeaderView::ResizeMode> modes;
  for (int c = 0; c < header->count(); ++c) modes.push_back(header->sectionResizeMode(c));
  if (old)
    for (int c = 1; c < header->count(); ++c)
      header->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  if (!panel->start()) {
    std::fprintf(stderr, "cannot start the study: %s\n", panel->lastError().toStdString().c_str());
    return;
  }
  QElapsedTimer tick;
  tick.start();
  qint64 last = 0, gap = 0;
  QTimer probe;
  probe.setInterval(5);
  probe.setTimerType(Qt::PreciseTimer);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = tick.nsecsElapsed();
    gap = std::max(gap, now - last);
    last = now;
  });
  probe.start();
  const double cpu0 = threadCpuSeconds();
  runLoopFor(seconds * 1000);
  const double load = (threadCpuSeconds() - cpu0) / (tick.elapsed() / 1000.0);
  probe.stop();
  int rowsDone = 0;
  for (int r = 0; r < panel->table()->rowCount(); ++r)
    rowsDone += panel->runState(r) == RunState::Done;
  panel->cancel();
  runLoopFor(60000, [&] { return !panel->isRunning(); });
  for (int c = 0; c < header->count(); ++c) header->setSectionResizeMode(c, modes[c]);
  std::printf(
      "study (%s):          max event-loop gap %.1f ms over %d s, GUI thread %.1f %% of a "
      "core (%d of %d runs done, %d episodes each)\n",
      old ? "old" : "now", gap / 1e6, seconds, 100.0 * load, rowsDone, panel->table()->rowCount(),
      episodes);
}

int main(int argc, char** argv) {
  int episodes = 20000, maxSteps = 3000, rounds = 3;
  int hourSteps = 13, studyEpisodes = 300, studySeconds = 8;
  bool appOnly = false;
  int probeMs = 5;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--episodes"))
      episodes = std::atoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--max-steps"))
      maxSteps = std::atoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--rounds"))
      rounds = std::max(1, std::atoi(argv[k + 1]));
    else if (!std::strcmp(argv[k], "--probe-ms"))
      probeMs = std::max(0, std::atoi(argv[k + 1]));
    else if (!std::strcmp(argv[k], "--hours"))
      hourSteps = std::max(0, std::atoi(argv[k + 1]));
    else if (!std::strcmp(argv[k], "--study-episodes"))
      studyEpisodes = std::max(1, std::atoi(argv[k + 1]));
    else if (!std::strcmp(argv[k], "--study-seconds"))
      studySeconds = std::max(0, std::atoi(argv[k + 1]));
    else if (!std::strcmp(argv[k], "--app-only"))
      appOnly = std::atoi(argv[k + 1]) != 0;
    else {
      std::fprintf(
          stderr,
          "usage: %s [--episodes N] [--max-steps N] [--rounds N] [--app-only 1] [--probe-ms N] "
          "[--hours N] [--study-episodes N] [--study-seconds N]\n",
          argv[0]);
      return 2;
    }
  }
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setOrganizationName("oceanrl-bench");
  QApplication::setApplicationName("oceanrl-bench");

  ui::MainWindow window;
  window.setQuietErrors(true);
  window.resize(1600, 1000);
  const QString data = ui::MainWindow::bundledDataPath();
  if (data.isEmpty() || !window.openFile(data)) {
    std::fprintf(stderr, "cannot open the bundled data: %s\n",
                 window.lastError().toStdString().c_str());
    return 1;
  }
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) std::fprintf(stderr, "the window was not exposed\n");
  window.panel()->episodesBox()->setValue(episodes);
  window.panel()->maxStepsBox()->setValue(maxSteps);
  RunSettings s = window.panel()->settings();
  s.mission = window.mission();

  // What the stall probe alone costs the GUI thread, on the idle window.
  auto probeTicks = [probeMs](QTimer* probe, std::function<void()> onTick) {
    if (probeMs <= 0) return;
    probe->setInterval(probeMs);
    probe->setTimerType(Qt::PreciseTimer);
    QObject::connect(probe, &QTimer::timeout, onTick);
    probe->start();
  };
  double idleLoad = 0;
  {
    runLoopFor(1500);  // first let the window settle (first layout, the baseline plan)
    QElapsedTimer idle;
    QTimer probe;
    probeTicks(&probe, [] {});
    idle.start();
    const double cpu0 = threadCpuSeconds();
    runLoopFor(2000);
    idleLoad = (threadCpuSeconds() - cpu0) / (idle.elapsed() / 1000.0);
  }

  // Rounds alternate headless and app runs, so each round's ratio compares runs made under the
  // same load; the summary gives each figure's median over the rounds and its range.
  double steps = 0, headlessSteps = 0;
  std::vector<double> headlessRates, workerRates, appRates, ratios, snapshotRates, redrawRates,
      guiLoads;
  qint64 maxGap = 0;
  bool same = true;
  for (int round = 0; round < rounds; ++round) {
    double roundHeadless = 0;
    if (!appOnly) {  // Headless: the same Trainer loop the command line runs, on this thread.
      Trainer trainer(window.field(), s);
      const auto t0 = std::chrono::steady_clock::now();
      trainer.run();
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      headlessSteps = static_cast<double>(trainer.totalSteps());
      roundHeadless = headlessSteps / secs;
      headlessRates.push_back(roundHeadless);
    }
    if (!appOnly) {  // The worker thread alone, snapshots consumed but nothing drawn.
      QThread thread;
      ui::TrainingWorker worker(window.field(), s);
      worker.moveToThread(&thread);
      bool finished = false;
      QObject ctx;
      QObject::connect(&worker, &ui::TrainingWorker::snapshot, &ctx,
                       [&](const ui::TrainingSnapshot&) { worker.acknowledgeSnapshot(); });
      QObject::connect(&worker, &ui::TrainingWorker::finished, &ctx,
                       [&](bool) { finished = true; });
      QObject::connect(&thread, &QThread::started, &worker, &ui::TrainingWorker::run);
      QElapsedTimer w;
      w.start();
      thread.start();
      runLoopFor(600000, [&] { return finished; });
      workerRates.push_back(headlessSteps / (w.elapsed() / 1000.0));
      thread.quit();
      thread.wait();
    }
    // In the app: the worker thread, live plots and paths, the window redrawing.
    QSignalSpy done(&window, &ui::MainWindow::trainingFinished);
    const int snapshots0 = window.snapshotsReceived(), refreshes0 = window.refreshes();
    QElapsedTimer wall;
    wall.start();
    const double cpu0 = threadCpuSeconds();
    if (!window.startTraining()) {
      std::fprintf(stderr, "cannot start: %s\n", window.lastError().toStdString().c_str());
      return 1;
    }
    QElapsedTimer tick;
    tick.start();
    qint64 last = 0, gap = 0;
    QTimer probe;
    probeTicks(&probe, [&] {
      const qint64 now = tick.nsecsElapsed();
      gap = std::max(gap, now - last);
      last = now;
    });
    runLoopFor(600000, [&] { return done.count() > 0; });
    const double secs = wall.elapsed() / 1000.0;
    const double guiCpu = threadCpuSeconds() - cpu0;
    probe.stop();
    steps = 0;
    for (const EpisodeStats& e : window.history()) steps += e.steps;
    same = same && (appOnly || steps == headlessSteps);
    appRates.push_back(steps / secs);
    if (!appOnly) ratios.push_back(steps / secs / roundHeadless);
    snapshotRates.push_back((window.snapshotsReceived() - snapshots0) / secs);
    redrawRates.push_back((window.refreshes() - refreshes0) / secs);
    guiLoads.push_back(guiCpu / secs);
    maxGap = std::max(maxGap, gap);
    std::printf(
        "round %d: headless %.0f steps/s, app %.0f steps/s (%.1f %% of this round's headless), "
        "GUI thread %.1f %% of a core, %.1f redraws/s, max gap %.1f ms\n",
        round + 1, roundHeadless, steps / secs, 100.0 * steps / secs / roundHeadless,
        100.0 * guiCpu / secs, (window.refreshes() - refreshes0) / secs, gap / 1e6);
  }
  std::printf("settings:            %d episodes, step limit %d, bundled SCB field, %d rounds\n",
              episodes, maxSteps, rounds);
  std::printf("(each figure: median [lowest - highest] over the rounds)\n");
  std::printf("headless steps/s:    %s  (%.0f steps per run)\n", spread(headlessRates).c_str(),
              headlessSteps);
  std::printf("worker alone steps/s: %s  (thread, no window)\n", spread(workerRates).c_str());
  std::printf("app steps/s:         %s  (wall time from Start to the finished signal)\n",
              spread(appRates).c_str());
  std::printf("app / headless:      %s %%  (per round, the two runs side by side)\n",
              spread(ratios, 100.0, "%.1f").c_str());
  std::printf("same results:        %s\n", same ? "yes" : "NO");
  std::printf("snapshots per s:     %s\n", spread(snapshotRates, 1.0, "%.1f").c_str());
  std::printf("redraws per s:       %s\n", spread(redrawRates, 1.0, "%.1f").c_str());
  std::printf(
      "GUI thread CPU:      %s %% of one core while training (%.1f %% of it the probe's, "
      "idle)\n",
      spread(guiLoads, 100.0, "%.1f").c_str(), 100.0 * idleLoad);
  std::printf("max event-loop gap:  %.1f ms (longest wait between 5 ms timer ticks, all rounds)\n",
              maxGap / 1e6);
  const double appSteps = steps;

  // Cost of one redraw of each view with the whole run on it.
  QElapsedTimer t;
  t.start();
  window.map()->replot(QCustomPlot::rpImmediateRefresh);
  const double mapMs = t.nsecsElapsed() / 1e6;
  t.restart();
  window.plots()->stepsPlot()->replot(QCustomPlot::rpImmediateRefresh);
  window.plots()->returnPlot()->replot(QCustomPlot::rpImmediateRefresh);
  const double plotsMs = t.nsecsElapsed() / 1e6;
  std::printf("redraw after run:    map %.1f ms, plots %.1f ms\n", mapMs, plotsMs);
  if (hourSteps > 0) {
    if (auto* dock = window.findChild<QDockWidget*>("missionDock")) dock->raise();
    timeHours(window, hourSteps, true);
    timeHours(window, hourSteps, false);
  }
  if (studySeconds > 0) {
    timeStudy(window, studyEpisodes, studySeconds, true);
    timeStudy(window, studyEpisodes, studySeconds, false);
  }
  return same && appSteps > 0 ? 0 : 1;
}
