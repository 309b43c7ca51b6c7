// The ETA a page shows for a running job. The server's eta_s is the engine's own estimate: the
// wall time the rest of the run takes at the rate so far, up to the run's expected end, which
// in auto mode moves later whenever the AoR series loses its steadiness (engine/drum/progress.cpp).
// The progress it reports never goes back, so the raw ETA can rise while the progress bar still
// grows, and a reader trusts neither. Rule: while the progress grows within one phase, the ETA
// shown is the smaller of the server's and the last one shown counted down by the wall time
// since; when the progress has not grown since the last answer (the expected end moved and the
// progress waits for the run to catch up) or the phase changed (each phase has its own rate),
// the server's value is taken as it is. So the ETA never rises while the progress grows, and it
// still follows the server when the run really got longer.
export class EtaTracker {
  constructor() {
    this.shown = new Map(); // job id -> {progress, phase, raw, eta_s, at_ms}
  }

  // The ETA [s] to show for this job answer now, or null when it has none (not running).
  eta(job, now_ms = performance.now()) {
    if (job.status !== "running" || job.eta_s === null || job.eta_s === undefined) {
      this.shown.delete(job.id);
      return null;
    }
    const last = this.shown.get(job.id);
    const samePhase = last && last.phase === job.phase;
    // The same answer drawn again (another job of the table changed): the same ETA.
    if (samePhase && last.progress === job.progress && last.raw === job.eta_s) return last.eta_s;
    let eta = job.eta_s;
    if (samePhase && job.progress > last.progress)
      eta = Math.min(eta, Math.max(0, last.eta_s - (now_ms - last.at_ms) / 1000));
    this.shown.set(job.id, { progress: job.progress, phase: job.phase, raw: job.eta_s, eta_s: eta, at_ms: now_ms });
    return eta;
  }
}
