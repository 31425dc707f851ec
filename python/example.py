from lammps import lammps
import lbspinner
lmp = lammps(cmdargs=["-var", "steps", "2000"])
lbspinner.register(lmp)
lmp.file("lammps-inputs/single_spinner.in")
