// Test stand-in for LAMMPS's plugin API header (PLUGIN package), which Debian's LAMMPS does not
// ship. It declares the documented plugin record so that cmake/ can be built and link-checked
// here; a real plugin build uses the header of the LAMMPS that loads the plugin.
#ifndef LBSPINNER_TEST_LAMMPSPLUGIN_H
#define LBSPINNER_TEST_LAMMPSPLUGIN_H

extern "C" {
typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);

typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
}

#endif
