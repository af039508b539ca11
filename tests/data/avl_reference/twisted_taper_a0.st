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

  Alpha =   0.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =  -0.00061     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =  -0.00000     Cmtot =   0.00071
  CZtot =  -0.05107     Cntot =   0.00000     Cn'tot =   0.00000

  CLtot =   0.05107
  CDtot =   0.00061
  CDvis =   0.00000     CDind =   0.00061
  CLff  =   0.05107     CDff  =   0.00060    | Trefftz
  CYff  =   0.00000         e =    0.1719    | Plane  


 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.744112    CLb =  -0.000000
 y  force CY |    CYa =  -0.000000    CYb =  -0.000011
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.006307
 y  mom.  Cm |    Cma =   0.030833    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =  -0.000023

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   4.801177    CLr =   0.000000
 y  force CY |    CYp =   0.012665    CYq =  -0.000000    CYr =  -0.000019
 x' mom.  Cl'|    Clp =  -0.474955    Clq =  -0.000000    Clr =  -0.005761
 y  mom.  Cm |    Cmp =  -0.000000    Cmq =  -0.777225    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.002343    Cnq =  -0.000000    Cnr =  -0.000147

 Neutral point  Xnp =   0.437807
