/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::PeriodicImages

Description
    The periodic images of points in a mesh with translational cyclic
    patches: the translations of the mesh's cyclic patch pairs, and the map
    of a point (an unwrapped segment centre, which may lie any number of
    periods away) into the mesh.

    Each translational cyclic pair (cyclicPolyPatch, separated()) gives its
    separation() vector; pairs with the same translation (a cyclic boundary
    split into several pairs) count once; up to three linearly independent
    translations t_k. A point p has the coordinates c_k = d_k & p in the
    dual basis d_k (d_j & t_k = 1 when j = k, else 0), and the mesh points
    span [c_k^min, c_k^max] along t_k. The image of p is
    p - sum_k floor(c_k - c_k^min) t_k: the point less the whole
    translations that bring each c_k into [c_k^min, c_k^min + 1). For a mesh
    whose cyclic patches are planes normal to their translation (boxes,
    channels), which span one period (c_k^max - c_k^min = 1), that image lies
    inside the mesh whenever any image does; a mesh spanning more or less
    than one period along a translation is warned about at construction.

    The translations are combined over processors: in a decomposed case a
    cyclic pair split between processors has its faces on processorCyclic
    patches, and a processor may hold none of them; every processor ends with
    the same translations and the same bounds, so that the image of a point
    is the same on every processor (a processor that does not hold the image
    simply does not find it).

    Not supported (a FatalIOError on the boundary file, naming the patch:
    it stops the solver, where a FatalError in a function object's
    construction would only be a warning): rotational cyclic patches,
    and translational ones whose separation differs from face to face.
    cyclicAMI and cyclicACMI patches are not mapped through (a warning at
    construction): a fibre reaching them leaves the mesh (outOfMeshPolicy).

SourceFiles
    PeriodicImages.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_PeriodicImages_H
#define fiberFoam_PeriodicImages_H

#include "polyMesh.H"

namespace Foam
{
namespace fiberFoam
{

class PeriodicImages
{
    // Private data

        //- The translations, and the cyclic pair (owner patch name) of each
        List<vector> translations_;
        wordList pairs_;

        //- Dual basis of the translations and the mesh's lowest coordinate
        //  c_k along each
        List<vector> dual_;
        List<scalar> lowest_;


public:

    // Constructors

        //- From the mesh's cyclic patches (collective in parallel)
        explicit PeriodicImages(const polyMesh& mesh);


    // Member Functions

        //- Any translational cyclic pair
        bool periodic() const { return !translations_.empty(); }

        const List<vector>& translations() const { return translations_; }

        //- Owner patch of the cyclic pair of each translation
        const wordList& pairs() const { return pairs_; }

        //- The image of p in the mesh (p itself, bit for bit, when it lies
        //  within one period of the mesh along every translation)
        point image(const point& p) const;

        //- "<pair> translation <t>, ..." for messages
        void writeTranslations(Ostream& os) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
