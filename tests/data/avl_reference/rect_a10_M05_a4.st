 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: rect_a10: rectangular flat wing, c = 1, b = 10, A = 10      
     # Surfaces =   2
     # Strips   = 160
     # Vortices =4800

  Sref =  10.000       Cref =  1.0000       Bref =  10.000    
  Xref = 0.25000       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   4.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.500     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.02162     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =   0.00000     Cmtot =   0.00275
  CZtot =  -0.37600     Cntot =   0.00000     Cn'tot =  -0.00000

  CLtot =   0.37659
  CDtot =   0.00466
  CDvis =   0.00000     CDind =   0.00466
  CLff  =   0.37691     CDff  =   0.00467    | Trefftz
  CYff  =   0.00000         e =    0.9679    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   5.376144    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.000000
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.028474
 y  mom.  Cm |    Cma =   0.039086    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.001991

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   5.472312    CLr =   0.000000
 y  force CY |    CYp =   0.056949    CYq =   0.000000    CYr =  -0.003982
 x' mom.  Cl'|    Clp =  -0.617569    Clq =   0.000000    Clr =   0.097085
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -0.839135    Cmr =  -0.000000
 z' mom.  Cn'|    Cnp =  -0.027113    Cnq =   0.000000    Cnr =  -0.001873

 Neutral point  Xnp =   0.242730

 Clb Cnr / Clr Cnb  =   0.275919    (  > 1 if spirally stable )
