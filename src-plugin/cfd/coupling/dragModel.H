/*---------------------------------------------------------------------------*\
  liggghts-mcg: drag models of the DEM-CFD coupling (run-time selectable).
  GPL-2.0-or-later.

  couplingProperties, with 'drag' among its forceModels:
      dragProps { dragModel gidaspow; }     // or diFelice; an unknown name lists the valid ones

  Each law is one file pair (<name>Drag.H/.C) that registers itself in the run-time
  selection table, with its formula in physics/drag.h and its unit test.
  A model gives the coefficient K of the drag F = K (u_f - v) on one entity from its sample
  (particleSample: its regular volume V_g, primary diameter d_p, the void fraction, the fluid
  and the slip): volume-based CG scaling, beta(d_p) and l^3 times the primary particle's force
  (physics/drag.h).
\*---------------------------------------------------------------------------*/
#ifndef mcgDragModel_H
#define mcgDragModel_H

#include "dictionary.H"
#include "forceModel.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace mcg
{

class dragModel
{
public:
    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr, dragModel, dictionary, (const dictionary& dict), (dict)
    );

    dragModel(const dictionary&) {}
    //- the law that props (dragProps) names; coupling: couplingProperties, which must not
    //  name one itself any more
    static autoPtr<dragModel> New(const dictionary& props, const dictionary& coupling);
    virtual ~dragModel() = default;

    //- K [kg/s] of the drag on the sampled entity
    virtual scalar K(const particleSample& s) const = 0;
};


} // namespace mcg
} // namespace Foam

#endif
