// Stages 3-6 of the pipeline (paper §3.2): the unstructured zone, i.e. the domain minus the
// structured rings, filled with triangles. One header per stage:
//  3. "front"     front_stage.hpp     advancing-front point generation with the density h;
//  4. "delaunay"  delaunay_stage.hpp  Bowyer-Watson insertion, or Lo's Delaunay advancing front;
//  5. "recover"   recovery_stage.hpp  boundary recovery by flips, Lawson flips, hole removal;
//  6. "smooth"    smooth_stage.hpp    Laplacian smoothing of the interior nodes.
#pragma once
#include "stages/delaunay_stage.hpp"
#include "stages/front_stage.hpp"
#include "stages/recovery_stage.hpp"
#include "stages/smooth_stage.hpp"
