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

  Alpha =   4.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.01171     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =   0.00000     Cmtot =   0.00209
  CZtot =  -0.33726     Cntot =  -0.00000     Cn'tot =   0.00000

  CLtot =   0.33725
  CDtot =   0.01184
  CDvis =   0.00807     CDind =   0.00377
  CLff  =   0.33752     CDff  =   0.00378    | Trefftz
  CYff  =   0.00000         e =    0.9596    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.815482    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.008070
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.025461
 y  mom.  Cm |    Cma =   0.029689    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.001780

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =   0.000000    CLq =   4.890474    CLr =  -0.000000
 y  force CY |    CYp =   0.050921    CYq =   0.000000    CYr =  -0.003561
 x' mom.  Cl'|    Clp =  -0.573606    Clq =   0.000000    Clr =   0.088723
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -0.733948    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.025775    Cnq =   0.000000    Cnr =  -0.004318

 Neutral point  Xnp =   0.243835

 Clb Cnr / Clr Cnb  =   0.696015    (  > 1 if spirally stable )
