/* Instruction counts per FMI call (issue 13), for callgrind: loads one FMU binary, instantiates
 * and initializes it, then runs <cycles> single-variable cycles: fmi2SetReal of <input vr>,
 * fmi2DoStep of 1 ms, fmi2GetReal of <output vr>. bench/RESULTS.md shows how it is used:
 *   cc -O2 -o /tmp/driver bench/callgrind_driver.c -ldl
 *   valgrind --tool=callgrind /tmp/driver <binary.so> <guid> <input vr> <output vr> <cycles>
 *   callgrind_annotate --inclusive=yes callgrind.out.* | grep -E 'fmi2(SetReal|GetReal|DoStep) '
 * (the counts divided by <cycles>). Plain C with the FMI 2.0 signatures declared by hand. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
typedef void* C;
typedef struct { void *logger, *a, *f, *s, *env; } CB;
static void logger(void*e,const char*n,int s,const char*c,const char*m,...){fprintf(stderr,"[%s %d] %s\n",n,s,m);}
int main(int argc,char**argv){
  void*h=dlopen(argv[1],RTLD_NOW); if(!h){fprintf(stderr,"%s\n",dlerror());return 1;}
  const char*guid=argv[2]; unsigned in=atoi(argv[3]), out=atoi(argv[4]); long n=atol(argv[5]);
  C (*inst)(const char*,int,const char*,const char*,const CB*,int,int)=dlsym(h,"fmi2Instantiate");
  int (*setup)(C,int,double,double,int,double)=dlsym(h,"fmi2SetupExperiment");
  int (*enter)(C)=dlsym(h,"fmi2EnterInitializationMode"); int (*exit_)(C)=dlsym(h,"fmi2ExitInitializationMode");
  int (*set)(C,const unsigned*,size_t,const double*)=dlsym(h,"fmi2SetReal");
  int (*get)(C,const unsigned*,size_t,double*)=dlsym(h,"fmi2GetReal");
  int (*step)(C,double,double,int)=dlsym(h,"fmi2DoStep");
  CB cb={(void*)logger,0,0,0,0};
  C c=inst("p",1,guid,"file:///tmp",&cb,0,0);
  if(!c){fprintf(stderr,"inst failed\n");return 1;}
  setup(c,0,0,0,0,0); enter(c); exit_(c);
  double t=0,y=0,s=0; int st=0;
  for(long k=0;k<n;k++){ double v=0.01*((k&255)/256.0); st|=set(c,&in,1,&v); st|=step(c,t,1e-3,1); st|=get(c,&out,1,&y); s+=y; t+=1e-3;}
  printf("status %d sum %g\n",st,s); return 0;}
