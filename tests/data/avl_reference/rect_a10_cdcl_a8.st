 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: rect_a10_cdcl: rect_a10 with a CDCL profile-drag polar      
     # Surfaces =   2
     # Strips   = 160
     # Vortices =4800

  Sref =  10.000       Cref =  1.0000       Bref =  10.000    
  Xref = 0.25000       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   8.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.06847     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =   0.00000     Cmtot =   0.00413
  CZtot =  -0.66827     Cntot =  -0.00000     Cn'tot =   0.00000

  CLtot =   0.67130
  CDtot =   0.02520
  CDvis =   0.01031     CDind =   0.01489
  CLff  =   0.67339     CDff  =   0.01504    | Trefftz
  CYff  =   0.00000         e =    0.9596    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.747118    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.010307
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.050426
 y  mom.  Cm |    Cma =   0.028820    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.007087

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   4.866667    CLr =  -0.000000
 y  force CY |    CYp =   0.100852    CYq =   0.000000    CYr =  -0.014174
 x' mom.  Cl'|    Clp =  -0.564986    Clq =   0.000000    Clr =   0.176328
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -0.728580    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.047576    Cnq =   0.000000    Cnr =  -0.010974

 Neutral point  Xnp =   0.243929

 Clb Cnr / Clr Cnb  =   0.442817    (  > 1 if spirally stable )
