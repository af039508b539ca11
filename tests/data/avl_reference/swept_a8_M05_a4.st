 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: swept_a8: flat swept tapered wing, A = 8, taper 0.5, c/4 swe
     # Surfaces =   2
     # Strips   = 160
     # Vortices =4800

  Sref =  12.500       Cref =  1.2963       Bref =  10.000    
  Xref =  1.6997       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   4.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.500     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.01831     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =  -0.00000     Cmtot =  -0.00462
  CZtot =  -0.32722     Cntot =   0.00000     Cn'tot =   0.00000

  CLtot =   0.32770
  CDtot =   0.00456
  CDvis =   0.00000     CDind =   0.00456
  CLff  =   0.32802     CDff  =   0.00441    | Trefftz
  CYff  =   0.00000         e =    0.9705    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.677247    CLb =  -0.000000
 y  force CY |    CYa =  -0.000000    CYb =   0.000000
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.064730
 y  mom.  Cm |    Cma =  -0.065708    Cmb =   0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.004526

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   4.105577    CLr =   0.000000
 y  force CY |    CYp =   0.149885    CYq =  -0.000000    CYr =  -0.010481
 x' mom.  Cl'|    Clp =  -0.482365    Clq =   0.000000    Clr =   0.089857
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -2.805417    Cmr =  -0.000000
 z' mom.  Cn'|    Cnp =  -0.043046    Cnq =  -0.000000    Cnr =  -0.000915

 Neutral point  Xnp =   1.717878

 Clb Cnr / Clr Cnb  =   0.145572    (  > 1 if spirally stable )
