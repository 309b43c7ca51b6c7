// Background priority for the threads that do long work beside the HTTP io threads (the server's
// compute pool, the refit loop): each lowers its own CPU priority once, so that on a busy machine
// the io threads answering health, jobs and predict get a core first. Linux: a thread's nice
// value is its own. Thread-safe: acts only on the calling thread.
#pragma once

namespace repose::service {

// How much nicer than the process a background thread runs (capped at nice 19).
inline constexpr int kBackgroundNice = 10;

// Lowers the calling thread's priority by kBackgroundNice; later calls on that thread do nothing.
void lower_this_thread_priority();

}  // namespace repose::service
