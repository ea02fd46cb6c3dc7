/* Instruction counts per FMI call (issue 13), for callgrind: loads one FMU binary, instantiates
 * and initializes it, then runs <cycles> single-variable cycles: fmi2SetReal of <input vr>,
 * fmi2DoStep of 1 ms, fmi2GetReal of <output vr>. bench/RESULTS.md shows how it is used:
 *   cc -O2 -o /tmp/driver bench/callgrind_driver.c -ldl
 *   valgrind --tool=callgrind /tmp/driver <binary.so> <guid> <input vr> <output vr> <cycles>
 *   callgrind_annotate --inclusive=yes callgrind.out.* | grep -E 'fmi2(SetReal|GetReal|DoStep) '
 * (the counts divided by <cycles>). Plain C with the FMI 2.0 signatures declared by hand.
 * Optional arguments after <cycles>: <vr>=<value> sets a Real parameter before initialization
 * (e.g. the nonlinear variants: QuarterCar2DOF's bump_stop.stiffness, 208=1e7), and
 * rate=<vr> drives the road of benches/nonlinear instead of the sawtooth: <input vr> its height,
 * <vr> its rate, a random slope from the same generator (fmi2SetReal counts then include both
 * calls); mask=<bits> makes only some calls of the cycle (1 fmi2SetReal, 2 fmi2DoStep,
 * 4 fmi2GetReal; 0 none: the loop alone), for whole-program counts per call without symbols
 * (scripts/callgrind.sh). Without them the default cycle above. */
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
  int rate=-1, mask=7;
  for(int a=6;a<argc;a++){
    unsigned p; double v;
    if(sscanf(argv[a],"rate=%u",&p)==1) rate=(int)p;
    else if(sscanf(argv[a],"mask=%u",&p)==1) mask=(int)p;
    else if(sscanf(argv[a],"%u=%lf",&p,&v)==2){ if(set(c,&p,1,&v)){fprintf(stderr,"set %s failed\n",argv[a]);return 1;} }
    else {fprintf(stderr,"argument %s: <vr>=<value>, rate=<vr> or mask=<bits>\n",argv[a]);return 1;}
  }
  setup(c,0,0,0,0,0); enter(c); exit_(c);
  double t=0,y=0,s=0; int st=0;
  double height=0; unsigned long long seed=11;
  for(long k=0;k<n;k++){ double v=0.01*((k&255)/256.0), slope=0;
    if(rate>=0){ seed=seed*6364136223846793005ULL+1442695040888963407ULL;
      slope=((double)(seed>>11)/9007199254740992.0-0.5)*0.4-height*2.0; v=height; }
    if(mask&1) st|=set(c,&in,1,&v);
    if(rate>=0&&(mask&1)){ unsigned r=(unsigned)rate; st|=set(c,&r,1,&slope); }
    if(rate>=0) height+=slope*1e-3;
    if(mask&2) st|=step(c,t,1e-3,1);
    if(mask&4) st|=get(c,&out,1,&y);
    s+=y; t+=1e-3;}
  printf("status %d sum %g\n",st,s); return 0;}
