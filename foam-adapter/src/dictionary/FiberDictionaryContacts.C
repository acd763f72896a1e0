/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberDictionary: the contacts between fibres (off unless a 'contacts'
    dictionary is given; the core's contacts/, docs/contacts.md).
\*---------------------------------------------------------------------------*/

#include "FiberDictionary.H"
#include "DictionaryReading.H"
#include "FiberSchema.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberDictionary::readContacts(const dictionary& dict)
{
    // Off by default: a cloud without 'contacts' searches nothing
    fiberfoam_contact_params_default(&contacts_);
    if (!dict.found("contacts", keyType::LITERAL))
    {
        return;
    }
    const dictionary& cd = getSubDict
    (
        dict, "contacts",
        "a dictionary, e.g. contacts { model constraint; staticFriction 0.4;"
        " kineticFriction 0.3; }"
    );
    checkKnownEntries(cd, contactsEntries, "'contacts'");

    // A 'contacts' dictionary switches them on: the constraint model unless
    // it says otherwise
    static const Enum<int32_t> models
    ({
        {FIBERFOAM_CONTACTS_NONE, "none"},
        {FIBERFOAM_CONTACTS_CONSTRAINT, "constraint"},
        {FIBERFOAM_CONTACTS_REPULSIVE, "repulsive"}
    });
    contacts_.model = getKeywordOr
    (
        cd, "model", models, int32_t(FIBERFOAM_CONTACTS_CONSTRAINT),
        "constraint (no overlap, the step set by geometry), repulsive (the"
        " explicit repulsion of Schmid, Switzer & Klingenberg, with its step"
        " limit) or none"
    );
    Info<< "    contacts: model " << models.get(contacts_.model) << nl;
    if (contacts_.model == FIBERFOAM_CONTACTS_NONE)
    {
        return;
    }
    contacts_.static_friction = getScalarOr(cd, "staticFriction", 0, 0, true);
    contacts_.kinetic_friction = getScalarOr(cd, "kineticFriction", 0, 0, true);
    if (contacts_.kinetic_friction > contacts_.static_friction)
    {
        badEntry
        (
            cd, "kineticFriction", show(contacts_.kinetic_friction),
            "a coefficient at most staticFriction ("
          + show(contacts_.static_friction) + ")"
        );
    }
    if (contacts_.model == FIBERFOAM_CONTACTS_CONSTRAINT)
    {
        contacts_.tolerance =
            getScalarOr(cd, "tolerance", contacts_.tolerance, 0, false);
        contacts_.max_passes = uint32_t
        (
            getLabelOr(cd, "maxPasses", label(contacts_.max_passes), 1, labelMax)
        );
        if (cd.found("shearRate", keyType::LITERAL))
        {
            badEntry
            (
                cd, "shearRate",
                show(cd.lookupEntry("shearRate", keyType::LITERAL).stream()),
                "only with model repulsive (the constraint model has no force"
                " scale)"
            );
        }
    }
    else
    {
        // The repulsive force scales with a shear rate: the flow's is not
        // known in general, so it is asked for
        contacts_.shear_rate = getScalar(cd, "shearRate", 0, false);
        for (const word key : {"tolerance", "maxPasses"})
        {
            if (cd.found(key, keyType::LITERAL))
            {
                badEntry
                (
                    cd, key, show(cd.lookupEntry(key, keyType::LITERAL).stream()),
                    "only with model constraint"
                );
            }
        }
    }
}


// ************************************************************************* //
