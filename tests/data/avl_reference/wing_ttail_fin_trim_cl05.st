 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: wing_ttail_fin: swept dihedral wing, vertical fin, T-tail   
     # Surfaces =   5
     # Strips   = 160
     # Vortices =4800

  Sref =  10.800       Cref = 0.93300       Bref =  12.000    
  Xref = 0.45000       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   5.80500     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.04401     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =   0.00000     Cmtot =  -0.00000
  CZtot =  -0.49810     Cntot =   0.00000     Cn'tot =  -0.00000

  CLtot =   0.50000
  CDtot =   0.00660
  CDvis =   0.00000     CDind =   0.00660
  CLff  =   0.50005     CDff  =   0.00643    | Trefftz
  CYff  =   0.00000         e =    0.9280    | Plane  

   aileron         =   0.00000
   rudder          =   0.00000
   elevator        =  -9.42579

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   5.974016    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.405321
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.137021
 y  mom.  Cm |    Cma =  -5.206627    Cmb =   0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.133953

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =  17.742700    CLr =   0.000000
 y  force CY |    CYp =  -0.042297    CYq =   0.000000    CYr =   0.328653
 x' mom.  Cl'|    Clp =  -0.598145    Clq =   0.000000    Clr =   0.166329
 y  mom.  Cm |    Cmp =   0.000000    Cmq = -50.092138    Cmr =  -0.000000
 z' mom.  Cn'|    Cnp =  -0.046675    Cnq =  -0.000000    Cnr =  -0.110430

                  aileron      d1     rudder       d2     elevator     d3 
                  ----------------    ----------------    ----------------
 z' force CL |   CLd1 =  -0.000000   CLd2 =   0.000000   CLd3 =   0.011443
 y  force CY |   CYd1 =  -0.000754   CYd2 =  -0.004698   CYd3 =   0.000000
 x' mom.  Cl'|   Cld1 =  -0.004809   Cld2 =  -0.000502   Cld3 =   0.000000
 y  mom.  Cm |   Cmd1 =   0.000000   Cmd2 =   0.000000   Cmd3 =  -0.054827
 z' mom.  Cn'|   Cnd1 =  -0.000160   Cnd2 =   0.001691   Cnd3 =  -0.000000
 Trefftz drag| CDffd1 =  -0.000000 CDffd2 =   0.000000 CDffd3 =   0.000074
 span eff.   |    ed1 =   0.000000    ed2 =  -0.000000    ed3 =   0.031866



 Neutral point  Xnp =   1.263152

 Clb Cnr / Clr Cnb  =   0.679134    (  > 1 if spirally stable )
