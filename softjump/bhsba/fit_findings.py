"""What the BH-SBA fit leaves open, in the validation page's words (`fit.BhsbaFit.findings`).

The texts that do not depend on the fitted values; models/bhsba/README.md "Fit" and
"Swing ordering" carry the figures behind them.
"""

from __future__ import annotations

FINDINGS: tuple[str, ...] = (
    (
        "The 1-sigma column is not an uncertainty: the crawl speeds are chaotic in the unknowns "
        "(the gaits bifurcate, and the standing BH-SBA stops snapping near 5 mm pretension), so "
        "the finite-difference Jacobian at the fitted point is dominated by them (several 1-sigma "
        "exceed their bounds). With 100 global points instead of 40 the fit keeps both orderings "
        "(crawlers 95.6 > 78.3 > 55.0 mm/s) but the H-SBA crawler leaves its band (+48 %, "
        "SBA / H-SBA 1.42): not adopted (models/bhsba/README.md 'Fit')."
    ),
    (
        "Movie S2's three swings cannot be met by one section of S-2's homogenised model: for "
        "any chamber face A_c, offset e and squeeze share beta, and any stiffness up to the one "
        "that keeps Fig. S7's 60 deg lock at 7.2 mm, the BH-SBA's snap at 20 kPa (6 mm) and the "
        "H-SBA's 60 deg at 80 kPa need a bend lever 4.2x what the SBA's 60 deg at 38 kPa allows, "
        "so that free SBA would bend 60 deg by 9.1 kPa (softjump.bhsba.swing_order). Missing "
        "from S-2: the actuator held on the spine is softer against its lever than the free one "
        "(attachment slip or compliance of the actuators on the links, or a section that "
        "stiffens as it inflates). The model therefore bends the free SBA on the FEM of its "
        "section with the seed's Yeoh Ecoflex-50 (sba_fem.json) and keeps S-2's E = 35 kPa on "
        "the spine: the swing ordering holds."
    ),
    (
        "Movie S4's BH-SBA crawler reaches under half of 174.4 mm/s, and the fit that puts it "
        "ahead of the SBA crawler (on its FEM section, no longer chaotic) takes the H-SBA out of "
        "its band (+33 %); it is ahead by 1 % (88.5 against 87.5 mm/s over the tests' start "
        "ensembles, inside the BH-SBA's own spread of 2.9 mm/s), a marginal ordering. The fast "
        "BH-SBA and the slow H-SBA (37.1 mm/s) conflict under one set "
        "of legs, pads and supply. "
        "Alone, the BH-SBA reaches 165-196 mm/s inside the bounds (35 mm legs, 4-5 mm "
        "pretension), but there the H-SBA crawls 107-129 mm/s. Compliant legs and feet that "
        "store and return the snap's energy were built and screened (hinged legs 2e-3-0.2 "
        "N m/rad, sprung pads 25-1000 N/m, damping ratio 0.05-1): wherever the BH-SBA reaches "
        "its band (>= 122 mm/s) BH-SBA / H-SBA is at most 1.98 (seed 4.7), and higher ratios "
        "come only with both slowed (BH-SBA < 77 mm/s). What sets it is the H-SBA's stroke at 20 kPa "
        "(one face bends it 36.6 deg quasi-statically, 92-103 deg peak to peak in the gait), "
        "which no foot changes; the seed's ratio needs an H-SBA amplitude near 12 deg at 20 kPa "
        "that still reaches 60 deg at 80 kPa, a threshold our linear face does not have."
    ),
    (
        "Coulomb friction in the spine's hinge (BhsbaParams.spine_friction_torque_nm, MuJoCo "
        "frictionloss) was tried as that threshold: before the planar state the BH-SBA's face "
        "climbs against it too, so Fig. S7's 8 mm at 30 kPa and Movie S2's 6 mm at 20 kPa allow "
        "at most 1.0 mN m (softjump.bhsba.hinge_friction), which leaves the H-SBA a 34.6 deg bend "
        "at 20 kPa (the stroke law asks 12.2 deg; stalling it there needs 9.0 mN m); simulated, "
        "friction stops the BH-SBA's snap from 1.5 mN m while the H-SBA crawls on to 6 mN m. A "
        "threshold in the face fails the same way (the 6 mm snap needs 0.947 of the linear "
        "face's 20 kPa torque: H-SBA 35.4 deg, 36.3 mm/s). As a ninth fitted unknown the "
        "friction takes 0.21-0.52 mN m and the fits (cost 2.03-2.33) put the BH-SBA first "
        "(87-101 mm/s), all at 17.8-18.8 mm legs, where the standing BH-SBA crawler rests on its "
        "actuators, so those fits were not adopted; the leg bound's low end is now 26 mm (the "
        "feet alone carry the standing crawler at the 60 deg stop, measured), and inside it the "
        "fits keep the ordering only with the H-SBA's crawler out of band (models/bhsba/"
        "README.md 'Hinge friction'). Missing: the shared pin and face cannot tell the two spine "
        "variants apart; the crawler's contact must (feet that anchor under the snap and slip "
        "under the H-SBA's slow stroke)."
    ),
    (
        "A supply per Fig. S7's caption was tried (`BhsbaParams(supply_model='orifice')`, a "
        "turbulent restriction passing 3 L/min at a 30 kPa drop): it slows the fill near the "
        "supply pressure, which delays the 20 kPa BH-SBA (it waits for ~19 kPa) more than the SBA, "
        "so Movie S2's ordering moves the wrong way; not adopted."
    ),
)
