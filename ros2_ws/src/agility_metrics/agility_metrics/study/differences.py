"""Why the study's reproduction differs from the thesis where it does: the mechanisms,
stated once for the report (the numbers are in the tables)."""

#: (title, text) per difference
KNOWN_DIFFERENCES = (
    ("Trajectory 1 points (Tables 23, 26)",
     "M_final and the down-range distance are at the end of the loop (gamma = 360 deg), "
     "time, altitude and energy at its mid point, the top, as the thesis's column names say "
     "(its h_mid and E_mid give M 0.377 at the top, not the tabulated M_final 0.4240). The "
     "down-range distance at the loop's end is the most sensitive output: it is what is "
     "left of two nearly cancelling halves of the loop. Table 23's baseline column is not "
     "the continuation of its own variation runs: every distance row has its minimum at "
     "the baseline, and in every mode a quadratic through the four variation runs puts "
     "M_final at .4276-.4291 there, not the printed .4240 (study.causes)."),
    ("Trajectory 2 geometry (Tables 24, 27)",
     "Fig. 31 is missing; one roll reversal with 76-deg legs fits Table 24's distance and "
     "time (study.settings). Mach, altitude and energy are not fitted and agree within "
     "2.3 %, because the F-99A's polar is on the normal-force coefficient: the thesis's "
     "max-g turns lose energy at M 0.4 although Table 21's point bleed rate is +1.19 kt/s."),
    ("Trajectory 3 control-rate studies (Table 28)",
     "Table 25 (instant unload and power) reproduces to 1.3 %, so the aircraft's acceleration "
     "is right. Table 28's baselines take longer than our -2 g/s unload to 0 g (4.5 s for "
     "4.8, 5.5 s for 6.2) and the g-onset one dives less (-13.1 vs -11.4 deg): the thesis's "
     "unload behaves like ours at about -1.5 g/s: flown at 0.7 to 0.8 of the stated rate, "
     "all ten baseline outputs of Table 28 are within 10 % (tests/test_study_unload.py), "
     "and Table 25 is unchanged. But Table 31's 1-s mean pitch rates, from the same runs, "
     "agree with the stated rate (ours 22.7 against 20.7 deg/s at -2 g/s; 16.0 at -1.5 "
     "g/s), so the thesis's unload is not simply a slower onset; what it was is not "
     "known. An unload target of 0.1 g would also bring both baselines within 10 % "
     "but moves Table 25's flight-path angle 11.5 % off. We fly the stated rate and target "
     "(-2 g/s of the normal load factor, to 0 g): the difference is in how the thesis "
     "flew the unload, which we do not tune."),
    ("Thrust at maximum g (Tables 3-5, T/W with the weight fixed)",
     "Where the F-99A pulls maximum g, our responses to thrust are 0.56-0.87 of the "
     "thesis's (max-g bleed rates and Herbst turn and pitch agility 0.79-0.87, V/V_c "
     "0.56-0.68, the loop's M_final 0.62); at 1 g they agree (1-g acceleration 0.95-1.0). "
     "The thesis's max-g bleed rates gain 0.281 / 0.273 / 0.252 kt/s per % of thrust at "
     "M 0.8 / 0.4 / 0.2728, ours 0.243 / 0.215 / 0.216: with the polar on the normal-force "
     "coefficient, the induced drag of T sin alpha takes back part of each added pound of "
     "thrust at alpha 20-30 deg. With the polar on the lift coefficient (T sin alpha free) "
     "and the same tables the model gains 0.278 / 0.257 / 0.235, the thesis's to 1-7 %, so "
     "the thesis's point code evidently had its polar on C_L, while its trajectories lose "
     "the energy of a polar on C_N (docs/f99a.md). The F-99A's K and thrust are fitted to "
     "Tables 20-22 under one basis for both; a point model on C_L would need them fitted "
     "again, which is not done."),
    ("Herbst axial agility (Tables 7, 9)",
     "Turn and pitch agility reproduce to 0.5 % (they follow psi'' = -psi' V'/V); axial "
     "agility depends on the rate of change of thrust minus drag along the path (thrust "
     "lapse and drag rise with Mach), which the reconstructed model does not pin: the "
     "thesis's thrust and drag curves (Figs. 12-18) are missing."),
    ("Kalviste and Dorn (Tables 14-19)",
     "Flown as the thesis did, without control-rate limits (its Kalviste metrics do not "
     "vary with roll, pitch or power rates); at the aircraft's own 80 deg/s roll and 10 g/s "
     "the roll-in makes the cycle up to 7 % longer and EA up to 22 % lower. EA is a small "
     "difference of large numbers and changes sign where the turn gains energy."),
    ("Eidetics axial agility: which transition time (Tables 10-12, 32)",
     "The thesis used two. Tables 10-12 take the P_s-state change time at a point (its "
     "Fig. 21 model input): our Delta P_s of 381 ft/s at M 0.2728, 1 g over 2.0 s gives "
     "Table 10's 190.7 ft/s^2 (point_metrics transition 'point'). Table 32 takes Eq. 3's "
     "larger of the spool and speed-brake times, 4 s x (1 + d) = 2-6 s (transition "
     "'eq3'); with it the same Delta P_s gives 95.4 ft/s^2 at 4 s, 35 % under the "
     "thesis's 146.6, because Table 32's Delta P_s = 586.4 ft/s is not the M 0.2728 state "
     "pair its title names but the M 0.4 one: Table 11's 293.292 ft/s^2 x 2.0 s = 586.6 "
     "ft/s (the model gives 586.6 there too, tests/metrics/test_metrics_thesis.py). So "
     "the thesis took Table 32's states at trajectory 2's Mach and Eq. 3's times; we "
     "evaluate it at the M 0.2728 it is labelled with. The slope (-1.280) is the same. "
     "The metrics runs carry both transitions (eidetics_axial: 'point', "
     "eidetics_axial_eq3: 'eq3')."),
    ("Eidetics pitch agility (Tables 29, 31)",
     "The 1-s mean pitch rate depends on how angle of attack builds during the g-onset: "
     "trajectory 1's is 26.7 deg/s against Table 29's 29.5 (the 5-s mean 25.9 against "
     "26.4), with the F-99A's one lift-curve slope for all subsonic Machs. "
     "Trajectory 3 ends before 5 s (the thesis's baseline too, at 4.8 s), so the 5-s mean "
     "is undefined for it here; the thesis printed one anyway."),
    ("Table 6, trajectory 3 pitch rows",
     "The thesis's 1-s and 5-s rows are swapped (Table 31's 1-s values fit to -2.263), and "
     "its power-rate column repeats the g-onset column; we follow its layout, compare "
     "against the printed and the reconstructed (unswapped) cells, and count the repeated "
     "cells once where the counts say 'without duplicates'."),
)


#: what the Mach of Table 13's TA maximum shows (tests/analysis/test_study_compare.py computes it)
TA_MAX_MACH_NOTE = (
    "Table 13's M_max (the Mach of the TA maximum) is 7.3 % high in every cell (ours at the "
    "corner, M 0.639; the thesis's 0.5958, where the available load factor is 8.68 g). "
    "The roll-capture time explains it: along the lift limit TA = psi'/t_c90(n) is nearly "
    "flat between 8.68 and 10 g, so the maximum sits at one end or the other depending on "
    "t_c90(10 g). The thesis's own cells imply 6.35 s at 8.68 g and 6.85 s at 10 g at "
    "M 0.64 (Table 13's corner TA), but 6.74 s at 10 g at M 0.8 (Table 12): its capture "
    "time depends on Mach as well as load factor. The F-99A's table is in load factor "
    "only and takes 6.80 s at 10 g; with 6.85 s the maximum moves to M 0.596 (TA_max and "
    "the corner TA then within 0.2 % of the thesis's) but Table 12's M 0.8 cell moves from "
    "-1.1 % to -1.9 %. A capture time in (n, M) would carry both; the aircraft file's "
    "roll-capture table has no Mach axis, so the model is left as it is.")
