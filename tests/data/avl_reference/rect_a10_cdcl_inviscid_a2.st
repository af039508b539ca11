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

  Alpha =   2.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.00495     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =   0.00000     Cmtot =   0.00105
  CZtot =  -0.16876     Cntot =  -0.00000     Cn'tot =   0.00000

  CLtot =   0.16883
  CDtot =   0.00095
  CDvis =   0.00000     CDind =   0.00095
  CLff  =   0.16886     CDff  =   0.00095    | Trefftz
  CYff  =   0.00000         e =    0.9596    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.832715    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.000000
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.012761
 y  mom.  Cm |    Cma =   0.029908    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.000446

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =   0.000000    CLq =   4.896462    CLr =  -0.000000
 y  force CY |    CYp =   0.025523    CYq =   0.000000    CYr =  -0.000891
 x' mom.  Cl'|    Clp =  -0.574493    Clq =   0.000000    Clr =   0.044476
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -0.735292    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.012989    Cnq =   0.000000    Cnr =  -0.000399

 Neutral point  Xnp =   0.243811
