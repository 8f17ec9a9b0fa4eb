#pragma once
/// figures/figure_catalog.h for Qt code. FigureSpec has a member named `signals`, which Qt
/// defines as a macro (qobjectdefs.h: `#define signals public`), so the header does not
/// compile after any Qt header. This includes it with the macro lifted; include it (not the
/// core header, nor figures/figure_run.h, which includes it) before anything else that might
/// pull it in. FigureSpec::signals cannot be named in Qt code: nothing here needs it.

#ifdef signals
#pragma push_macro("signals")
#undef signals
#include "figures/figure_catalog.h"
#pragma pop_macro("signals")
#else
#include "figures/figure_catalog.h"
#endif
