// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Parallel loops for our own filters. Debian builds VTK with the Sequential SMP backend as the
// default; where that is the backend in use, our loops run on STDThread instead (compiled in),
// without changing the backend for the rest of the process.
#ifndef dualvisParallel_h
#define dualvisParallel_h

#include <vtkSMPTools.h>

#include <cstring>
#include <string>

namespace dualvis
{

template <typename Functor>
void ParallelFor(vtkIdType begin, vtkIdType end, Functor&& functor)
{
  const char* backend = vtkSMPTools::GetBackend();
  if (backend && std::strcmp(backend, "Sequential") == 0)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config(std::string("STDThread")),
      [&]() { vtkSMPTools::For(begin, end, functor); });
  }
  else
  {
    vtkSMPTools::For(begin, end, functor);
  }
}

} // namespace dualvis

#endif
