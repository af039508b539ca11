 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: twisted_taper: flat tapered wing, A = 8, taper 0.4, unswept 
     # Surfaces =   2
     # Strips   = 160
     # Vortices =4800

  Sref =  12.500       Cref =  1.3265       Bref =  10.000    
  Xref = 0.44643       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   4.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.02026     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =  -0.00000     Cmtot =   0.00285
  CZtot =  -0.38099     Cntot =  -0.00000     Cn'tot =   0.00000

  CLtot =   0.38147
  CDtot =   0.00637
  CDvis =   0.00000     CDind =   0.00637
  CLff  =   0.38192     CDff  =   0.00636    | Trefftz
  CYff  =   0.00000         e =    0.9126    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.713096    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.000006
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.028450
 y  mom.  Cm |    Cma =   0.030435    Cmb =   0.000000
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.001960

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   4.789686    CLr =   0.000000
 y  force CY |    CYp =   0.047975    CYq =   0.000000    CYr =  -0.003425
 x' mom.  Cl'|    Clp =  -0.472968    Clq =   0.000000    Clr =   0.069564
 y  mom.  Cm |    Cmp =  -0.000000    Cmq =  -0.775332    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.024641    Cnq =  -0.000000    Cnr =  -0.001094

 Neutral point  Xnp =   0.437863

 Clb Cnr / Clr Cnb  =   0.228336    (  > 1 if spirally stable )
