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

  Alpha =   2.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.00430     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =   0.00000     Cmtot =  -0.00157
  CZtot =  -0.15075     Cntot =  -0.00000     Cn'tot =  -0.00000

  CLtot =   0.15081
  CDtot =   0.00097
  CDvis =   0.00000     CDind =   0.00097
  CLff  =   0.15084     CDff  =   0.00093    | Trefftz
  CYff  =   0.00000         e =    0.9714    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.316620    CLb =   0.000000
 y  force CY |    CYa =  -0.000000    CYb =   0.000000
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.029822
 y  mom.  Cm |    Cma =  -0.044922    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.001041

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   3.813665    CLr =   0.000000
 y  force CY |    CYp =   0.070410    CYq =  -0.000000    CYr =  -0.002459
 x' mom.  Cl'|    Clp =  -0.454906    Clq =  -0.000000    Clr =   0.041609
 y  mom.  Cm |    Cmp =   0.000000    Cmq =  -2.603758    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.020340    Cnq =  -0.000000    Cnr =  -0.000188

 Neutral point  Xnp =   1.713158

 Clb Cnr / Clr Cnb  =   0.129383    (  > 1 if spirally stable )
