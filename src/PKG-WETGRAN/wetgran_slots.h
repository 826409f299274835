/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   The slots of the analysis computes' global vectors (and of the stress array's rows and
   columns): one list per table, X(NAME, "meaning"), in output order (slot k of LAMMPS, 1-based,
   is entry k). Each compute's enum and size derive from its list; the LAMMPS include of index
   variables (examples/slots.lmp: variable contacts_z_c index 2 ...) and the Python table
   (python/wetgran/slot_table.py) are generated from this file by `wetgran slots --write`
   (python/wetgran/slots.py; the ctest tools.slots fails when they differ). A LAMMPS or Python
   name is the table's name and the entry's NAME in lower case: contacts_solid_fraction.
   A new slot: one line here (anywhere: scripts address slots by name), its value in the
   compute, its line in doc/compute_wetgran_*.rst, then `wetgran slots --write`.
------------------------------------------------------------------------- */

#ifndef LMP_WETGRAN_SLOTS_H
#define LMP_WETGRAN_SLOTS_H

// compute wetgran/contacts, global vector (doc/compute_wetgran_contacts.rst)
#define WETGRAN_SLOTS_CONTACTS(X)                                                          \
  X(Z, "z = z_c + z_d: interacting pairs per grain")                                       \
  X(Z_C, "contacts per grain")                                                              \
  X(Z_D, "distant bridged pairs per grain")                                                 \
  X(Z_PLUS, "compressive contacts (F_N > tolerance) per grain")                             \
  X(Z_MINUS, "tensile contacts (F_N < -tolerance) per grain")                               \
  X(Z_ZERO, "zero-force contacts (|F_N| <= tolerance) per grain")                           \
  X(N_CONTACTS, "number of contacts")                                                       \
  X(N_BRIDGES, "number of bridges (in contact or not)")                                     \
  X(N_DISTANT, "number of distant bridged pairs")                                           \
  X(LIQUID, "W = sum of V_m over the bridges")                                              \
  X(SATURATION, "S_w = W / (box volume - grain volume)")                                    \
  X(Z_RUPTURE, "z(D_r): neighbours within their rupture distance, per grain")               \
  X(BRIDGED_FRACTION, "z_d / (z(D_r) - z_c)")                                               \
  X(MEAN_FN, "<F_N> over interacting pairs (contacts and distant bridges)")                 \
  X(N_GRAINS, "grains in the group")                                                        \
  X(SOLID_FRACTION, "Phi = grain volume / box volume")

// compute wetgran/stress, global vector (doc/compute_wetgran_stress.rst)
#define WETGRAN_SLOTS_STRESS(X)                                                            \
  X(FABRIC_XX, "fabric tensor <n_a n_b> over contacts: xx")                                 \
  X(FABRIC_YY, "fabric tensor: yy")                                                         \
  X(FABRIC_ZZ, "fabric tensor: zz")                                                         \
  X(FABRIC_XY, "fabric tensor: xy")                                                         \
  X(FABRIC_XZ, "fabric tensor: xz")                                                         \
  X(FABRIC_YZ, "fabric tensor: yz")                                                         \
  X(FABRIC_1, "largest eigenvalue of the fabric tensor")                                    \
  X(FABRIC_2, "middle eigenvalue of the fabric tensor")                                     \
  X(FABRIC_3, "smallest eigenvalue of the fabric tensor")                                   \
  X(N_CONTACTS, "contacts the fabric is built from")                                        \
  X(MEAN_STRESS, "(sigma_xx + sigma_yy + sigma_zz)/3 of the total")

// compute wetgran/stress, rows of the global array: the parts of the stress
#define WETGRAN_SLOTS_STRESS_PARTS(X)                                                      \
  X(TOTAL, "the whole pair stress")                                                         \
  X(CONTACT, "pairs in contact")                                                            \
  X(DISTANT, "distant bridged pairs")                                                       \
  X(CAPILLARY, "capillary forces")                                                          \
  X(ELASTIC, "normal elastic forces")                                                       \
  X(VISCOUS, "normal viscous forces")                                                       \
  X(TANGENTIAL, "tangential (friction) forces")

// compute wetgran/stress, columns of the global array: the tensor components
#define WETGRAN_SLOTS_STRESS_COMPONENTS(X)                                                 \
  X(XX, "xx") X(YY, "yy") X(ZZ, "zz") X(XY, "xy") X(XZ, "xz") X(YZ, "yz")

// compute wetgran/equilibrium, global vector (doc/compute_wetgran_equilibrium.rst); a
// criterion holds when its ratio is < 1
#define WETGRAN_SLOTS_EQUILIBRIUM(X)                                                       \
  X(FORCE, "ratio of criterion 1: max net force / (tol_force F_1)")                         \
  X(MOMENT, "ratio of criterion 2: max net moment / (tol_moment F_1 d)")                    \
  X(STRESS, "ratio of criterion 3: stress residual / (tol_stress F_1 / d^2)")               \
  X(KINETIC, "ratio of criterion 4: kinetic energy per grain / (tol_kinetic F_1 d)")        \
  X(SATISFIED, "1 when every criterion holds, else 0 (also the global scalar)")             \
  X(F1, "F_1 = max(F_0, P d^2), the force scale of the tolerances")                         \
  X(INERTIAL_RATIO, "ratio of criterion 5: I / t_I (0 when 'inertial' is off)")             \
  X(INERTIAL, "I, the inertial number of the cell strain rate")

// compute wetgran/scales, global vector (doc/compute_wetgran_scales.rst)
#define WETGRAN_SLOTS_SCALES(X)                                                            \
  X(F0, "F_0 = pi <d> Gamma cos(theta)")                                                    \
  X(P_UNIT, "P_unit = F_0 / <d^2>, so that P* = P / P_unit")                                \
  X(D_R, "D_r, the rupture distance of the pair")                                           \
  X(W, "W = -int_0^D_r F_cap dh, the separation energy")                                    \
  X(V_STAR, "V* = sqrt(F_0 D_r / <m>), the agitation unit (thesis Eq. 3.8)")              \
  X(D_MEAN, "<d>")                                                                          \
  X(D2_MEAN, "<d^2>")                                                                       \
  X(M_MEAN, "<m>")                                                                          \
  X(DT_CRITICAL, "the critical time step of the stiffest contact")                         \
  X(V_SEPARATION, "sqrt(W / <m>), the separation threshold (thesis Eq. 3.10)")

// compute wetgran/clusters, global vector (doc/compute_wetgran_clusters.rst)
#define WETGRAN_SLOTS_CLUSTERS(X)                                                          \
  X(N_CLUSTERS, "clusters, isolated grains included")                                       \
  X(LARGEST, "grains in the largest cluster")                                               \
  X(ISOLATED, "grains without a link")                                                      \
  X(LARGEST_FRACTION, "grains in the largest cluster / grains in the group")

// an enumerator per entry: enum Value { WETGRAN_SLOTS_CONTACTS(WETGRAN_SLOT_ENUM) NVALUES };
#define WETGRAN_SLOT_ENUM(NAME, MEANING) NAME,

#endif
