// Rows of an image (or any numbered work items) shared by std::threads, for the CPU renderers.
// (host/raycast/gbuffer.cpp hands out its rows the same way.)
#pragma once

#include <functional>

namespace shclip::host {

// Calls shade_row(y) once for every y in [0, rows) on thread_count threads (the calling thread is
// one of them; <= 0 means std::thread::hardware_concurrency()), handing the rows out in order
// through an atomic counter. After each finished row progress(rows finished, rows) is called, under
// a lock (never concurrently, with a rising count), if it is not empty. The first exception a row
// throws stops the other threads after their current row and is rethrown here.
void for_each_row_in_parallel(int rows, int thread_count, const std::function<void(int)>& shade_row,
                              const std::function<void(int, int)>& progress);

}  // namespace shclip::host
