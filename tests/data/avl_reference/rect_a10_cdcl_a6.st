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

  Alpha =   6.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.03566     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =   0.00000     Cmtot =   0.00312
  CZtot =  -0.50391     Cntot =  -0.00000     Cn'tot =   0.00000

  CLtot =   0.50487
  CDtot =   0.01720
  CDvis =   0.00877     CDind =   0.00844
  CLff  =   0.50576     CDff  =   0.00848    | Trefftz
  CYff  =   0.00000         e =    0.9596    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.786868    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.008766
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.038036
 y  mom.  Cm |    Cma =   0.029326    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.003998

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   4.880526    CLr =  -0.000000
 y  force CY |    CYp =   0.076072    CYq =   0.000000    CYr =  -0.007995
 x' mom.  Cl'|    Clp =  -0.569966    Clq =   0.000000    Clr =   0.132737
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -0.731709    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.036602    Cnq =   0.000000    Cnr =  -0.006976

 Neutral point  Xnp =   0.243874

 Clb Cnr / Clr Cnb  =   0.500000    (  > 1 if spirally stable )
